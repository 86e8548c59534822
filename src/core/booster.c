#include "booster.h"

#include "earth.h"

void sj_booster_init(SjBooster *b, double launch_mass_kg, double thrust_ratio,
                     double isp_mps, double fuel_kg)
{
    b->thrust_N = thrust_ratio * launch_mass_kg * SJ_G0;
    b->flow_kgs = b->thrust_N / isp_mps;
    b->burn_s = fuel_kg / b->flow_kgs;
}
