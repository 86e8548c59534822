/* The spec table of sj.plot read into an SjPlotSpec (internal to the Lua
 * binding: lplot.c and lplot_spec.c). The strings it points to belong to
 * the spec table, which the caller keeps on the stack. */
#ifndef SJ_LPLOT_SPEC_H
#define SJ_LPLOT_SPEC_H

#include <lauxlib.h>
#include <lua.h>

#include "sj_plot.h"

#define SJL_PLOT_MAX_PANELS 16
#define SJL_PLOT_MAX_REFS 32
#define SJL_PLOT_MAX_SERIES 64

typedef struct SjlPlotSpec {
    SjPlotSpec s;
    const char *panels[SJL_PLOT_MAX_PANELS];
    SjPlotRef refs[SJL_PLOT_MAX_REFS];
    SjPlotStyle styles[SJL_PLOT_MAX_SERIES];
    SjPlotMarker markers[SJL_PLOT_MAX_SERIES];
    const char *colors[SJL_PLOT_MAX_SERIES];
    int text;
    int window;
    const char *group;
} SjlPlotSpec;

/* Reads the spec at idx (nil: all defaults) into sp; raises a Lua error
 * naming the field and the value for anything it cannot use. is_table: the
 * data is a table or rows (only those take `group`). */
void sjl_plot_read_spec(lua_State *L, int idx, SjlPlotSpec *sp, int is_table);

#endif
