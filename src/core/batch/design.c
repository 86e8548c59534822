#include "design.h"

#include <string.h>

#include "crng.h"

static const char *const design_names[SJ_DESIGN_NKINDS] = {"random", "lhs", "sobol"};

int sj_design_parse(const char *name)
{
    for (int k = 0; k < SJ_DESIGN_NKINDS; k++)
        if (!strcmp(name, design_names[k])) return k;
    return -1;
}

const char *sj_design_name(SjDesign d)
{
    return (unsigned)d < SJ_DESIGN_NKINDS ? design_names[d] : "?";
}

/* splitmix64's finaliser: a bijective 64-bit mix */
static uint64_t mix64(uint64_t z)
{
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

/* {==== keyed permutation ====} */

uint64_t sj_permute(uint64_t i, uint64_t n, uint64_t key)
{
    if (n <= 1) return 0;
    /* a Feistel network on 2h bits, 4^h >= n, walked until it lands in [0, n) */
    int h = 1;
    while (h < 32 && (1ULL << (2 * h)) < n) h++;
    uint64_t mask = (1ULL << h) - 1;
    uint64_t x = i;
    do {
        uint64_t L = x >> h, R = x & mask;
        for (uint64_t r = 0; r < 4; r++) {
            uint64_t F = mix64(key ^ mix64((r << 58) ^ R)) & mask;
            uint64_t nl = R;
            R = L ^ F;
            L = nl;
        }
        x = (L << h) | R;
    } while (x >= n);
    return x;
}

/* {==== Sobol' ====} */

/* Joe & Kuo (2008), new-joe-kuo-6.21201, dimensions 2 to 32: degree s,
 * coefficients a, initial direction numbers m_1..m_s. */
static const struct { unsigned s, a, m[8]; } joe_kuo[SJ_SOBOL_MAX_DIM - 1] = {
    {1, 0, {1}},                      {2, 1, {1, 3}},
    {3, 1, {1, 3, 1}},                {3, 2, {1, 1, 1}},
    {4, 1, {1, 1, 3, 3}},             {4, 4, {1, 3, 5, 13}},
    {5, 2, {1, 1, 5, 5, 17}},         {5, 4, {1, 1, 5, 5, 5}},
    {5, 7, {1, 1, 7, 11, 19}},        {5, 11, {1, 1, 5, 1, 1}},
    {5, 13, {1, 1, 1, 3, 11}},        {5, 14, {1, 3, 5, 5, 31}},
    {6, 1, {1, 3, 3, 9, 7, 49}},      {6, 13, {1, 1, 1, 15, 21, 21}},
    {6, 16, {1, 3, 1, 13, 27, 49}},   {6, 19, {1, 1, 1, 15, 7, 5}},
    {6, 22, {1, 3, 1, 15, 13, 25}},   {6, 25, {1, 1, 5, 5, 19, 61}},
    {7, 1, {1, 3, 7, 11, 23, 15, 103}}, {7, 4, {1, 3, 7, 13, 13, 15, 69}},
    {7, 7, {1, 1, 3, 13, 7, 35, 63}}, {7, 8, {1, 3, 5, 9, 1, 25, 53}},
    {7, 14, {1, 3, 1, 13, 9, 35, 107}}, {7, 19, {1, 3, 1, 5, 27, 61, 31}},
    {7, 21, {1, 1, 5, 11, 19, 41, 61}}, {7, 28, {1, 3, 5, 3, 3, 13, 69}},
    {7, 31, {1, 1, 7, 13, 1, 19, 1}}, {7, 32, {1, 3, 7, 5, 13, 19, 59}},
    {7, 37, {1, 1, 3, 9, 25, 29, 41}}, {7, 41, {1, 3, 5, 13, 23, 1, 55}},
    {7, 42, {1, 3, 7, 3, 13, 59, 17}},
};

/* direction numbers v[0..31] of dimension dim (Bratley & Fox's recurrence) */
static void sobol_directions(uint32_t dim, uint32_t v[32])
{
    if (dim == 0) {
        for (int k = 0; k < 32; k++) v[k] = 1u << (31 - k);
        return;
    }
    unsigned s = joe_kuo[dim - 1].s, a = joe_kuo[dim - 1].a;
    for (unsigned k = 0; k < s; k++) v[k] = joe_kuo[dim - 1].m[k] << (31 - k);
    for (unsigned k = s; k < 32; k++) {
        uint32_t x = v[k - s] ^ (v[k - s] >> s);
        for (unsigned j = 1; j < s; j++)
            if ((a >> (s - 1 - j)) & 1) x ^= v[k - j];
        v[k] = x;
    }
}

uint32_t sj_sobol_bits(uint64_t i, uint32_t dim)
{
    uint32_t v[32];
    sobol_directions(dim, v);
    uint64_t g = i ^ (i >> 1); /* Gray code */
    uint32_t x = 0;
    for (int k = 0; g && k < 32; k++, g >>= 1)
        if (g & 1) x ^= v[k];
    return x;
}

double sj_design_u(SjDesign d, uint64_t seed, uint64_t n, uint64_t i, uint32_t dim)
{
    switch (d) {
    case SJ_DESIGN_LHS: {
        uint64_t stratum = sj_permute(i, n, mix64(seed ^ mix64(0x1a5ULL + dim)));
        double u = ((double)stratum + sj_crng_uniform(seed, i, dim, 1)) / (double)n;
        return u < 1 ? u : 1 - 0x1.0p-53; /* the sum may round up to n */
    }
    case SJ_DESIGN_SOBOL: {
        uint32_t shift = (uint32_t)(sj_crng_bits(seed, 0, dim, 0x50b01u) >> 32);
        return ((double)(sj_sobol_bits(i, dim) ^ shift) + 0.5) * 0x1.0p-32;
    }
    default:
        return sj_crng_uniform(seed, i, dim, 0);
    }
}
