#include "sj_cancel.h"

int sj_cancel_requested(SjCancelFlag *flag)
{
    return flag && atomic_load(flag) != 0;
}
