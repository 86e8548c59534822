/* The right-hand side of a flight held on the Isp table's top Mach edge
 * (the cutoff policy's sliding mode, flight_slide.c), for the flight and
 * for the rows made later. Internal to the core. */
#ifndef SJ_FLIGHT_SLIDE_H
#define SJ_FLIGHT_SLIDE_H

#include "dynamics.h"
#include "integrate.h"

/* Under the model d (its engine as the slide's is: ramjet), the
 * derivatives dy at (t, y) of the flight held at M = M_edge: f (with ud)
 * with the engine off, plus the share of full throttle's thrust and fuel
 * flow at the edge that keeps dM/dt = 0, within [0, 1]; *share unclamped
 * (infinite without thrust), fo (may be NULL) the forces with that
 * thrust. Returns f's code. */
int sj_slide_eval(SjDynamics *d, SjRhs f, void *ud, double M_edge, double t, const double *y, double *dy,
                  SjForces *fo, double *share);

#endif
