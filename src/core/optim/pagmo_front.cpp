/* sj_front_hypervolume through pagmo's exact hypervolume algorithms. */
#include <new>
#include <stdexcept>
#include <vector>

#include <pagmo/utils/hypervolume.hpp>

extern "C" {
#include "front.h"
}

extern "C" int sj_front_hypervolume(const double *pts, int n, int m, const double *ref,
                                    double *hv, const char *field, SjErr *err)
{
    *hv = 0;
    if (m < 2 || m > 3)
        return sj_err(err, SJ_EINVAL, "%s: a hypervolume needs 2 or 3 objectives (got %d)", field, m);
    try {
        std::vector<pagmo::vector_double> keep;
        for (int i = 0; i < n; i++) {
            const double *p = pts + (size_t)i * (size_t)m;
            bool inside = true;
            for (int k = 0; k < m; k++) inside = inside && p[k] < ref[k];
            if (inside) keep.emplace_back(p, p + m);
        }
        if (keep.empty())
            return sj_err(err, SJ_EINVAL, "%s: no point of the front dominates the reference "
                          "point", field);
        pagmo::hypervolume h(keep, true);
        *hv = h.compute(pagmo::vector_double(ref, ref + m));
        return SJ_OK;
    } catch (const std::bad_alloc &) {
        return sj_err(err, SJ_ENOMEM, "%s: out of memory for the hypervolume", field);
    } catch (const std::exception &e) {
        return sj_err(err, SJ_EINVAL, "%s: hypervolume failed: %.180s", field, e.what());
    }
}
