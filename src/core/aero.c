#include "aero.h"

#include "earth.h"

double sj_midsection_area(double diameter_m)
{
    return SJ_PI * diameter_m * diameter_m / 4.0;
}
