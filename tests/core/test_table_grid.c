/* CSV text -> a grid: the formats (1-D, 2-D in km or m, comments, CRLF),
 * the shipped Table 1 CSV equal to the compiled table, and each malformed
 * input refused with a message naming the field, the file, the line and
 * the value. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isp.h"
#include "table_grid.h"
#include "tap.h"

static int parse(const char *text, SjGrid *g, SjErr *err)
{
    return sj_grid_parse_csv(text, strlen(text), "vehicle.cx_table", "t.csv", g, err);
}

/* text is refused by the parser or the check, with a message holding want */
static void refused(const char *text, const char *want, const char *what)
{
    SjGrid g;
    SjErr err = {0};
    int rc = parse(text, &g, &err);
    if (!rc) rc = sj_grid_check(&g, "vehicle.cx_table", "cx", 0, 10, &err);
    tap_ok(rc != 0 && strstr(err.msg, want) != NULL, "%s: %s", what, rc ? err.msg : "accepted");
}

static void formats(void)
{
    SjGrid g;
    SjErr err = {0};
    int rc = parse("# Cx of M\nM,cx\r\n 2.0 , 0.40\r\n\n3,0.35\n# the end\n4.5,0.3\n", &g, &err);
    tap_ok(rc == 0 && g.nM == 3 && g.nH == 0 && g.M[0] == 2 && g.M[2] == 4.5 && g.v[0][0] == 0.4 &&
               g.v[2][0] == 0.3,
           "1-D with comments, blanks, spaces and CRLF (%s)", rc ? err.msg : "ok");
    rc = parse("M \\ H_km,0,10.5\n1,1,2\n2,3,4\n", &g, &err);
    tap_ok(rc == 0 && g.nM == 2 && g.nH == 2 && g.H_m[1] == 10500 && g.v[1][0] == 3 && g.v[1][1] == 4,
           "2-D with H in km");
    rc = parse("M\\H_m,0,10500\n1,1,2\n2,3,4\n", &g, &err);
    tap_ok(rc == 0 && g.H_m[1] == 10500, "2-D with H in m");
    tap_ok(rc == 0 && sj_grid_check(&g, "vehicle.cx_table", "cx", 0, 10, &err) == 0, "which passes the check");
}

static void table1(void)
{
    FILE *f = fopen("share/skipjet/isp_table1.csv", "rb");
    static char buf[1 << 16];
    size_t n = f ? fread(buf, 1, sizeof buf, f) : 0;
    if (f) fclose(f);
    SjGrid g;
    SjErr err = {0};
    int rc = sj_grid_parse_csv(buf, n, "engine.isp_table", "isp_table1.csv", &g, &err);
    const SjIspTable *t = sj_isp_table1();
    int same = rc == 0 && g.nM == t->nM && g.nH == t->nH;
    for (int i = 0; same && i < t->nM; i++) {
        same &= g.M[i] == t->M[i];
        for (int j = 0; j < t->nH; j++) same &= g.H_m[j] == t->H_m[j] && g.v[i][j] == t->isp[i][j];
    }
    tap_ok(same, "share/skipjet/isp_table1.csv parses to the compiled Table 1, bit for bit (%s)", rc ? err.msg : "ok");
}

int main(void)
{
    formats();
    table1();
    refused("M,cx\n1,0.3\n2\n", "t.csv:3: expected 1 values after M, as the header has (got 0)", "a short 1-D row");
    refused("M \\ H_km,0,1,2\n1,1,2,3\n2,3,4\n", "t.csv:3: expected 3 values after M, as the header has (got 2)",
            "a ragged 2-D row");
    refused("M \\ H_km,0,1\n1,1,2,3\n2,3,4\n", "t.csv:2: expected 2 values after M, as the header has (got more than 2)",
            "a long 2-D row");
    refused("M,cx\n1,0.3\n1,0.2\n", "vehicle.cx_table.M[2]: must be in [0, 100] and increasing (got 1)",
            "a Mach axis not increasing");
    refused("M \\ H_km,5,2\n1,1,2\n2,3,4\n", "vehicle.cx_table.H[2]: must be in [0, 1e+06] m and increasing (got 2000)",
            "an altitude axis not increasing");
    refused("M,cx\n1,nan\n2,0.3\n", "vehicle.cx_table.cx[1]: must be in [0, 10] (got nan)", "a NaN value");
    refused("M,cx\n1,0.3\n2,-0.1\n", "vehicle.cx_table.cx[2]: must be in [0, 10] (got -0.1)", "a negative value");
    refused("M \\ H_km,0,1\n1,1,2\n2,3,-4\n", "vehicle.cx_table.cx[2][2]: must be in [0, 10] (got -4)",
            "a negative value in a grid");
    refused("M,cx\n1,0.3\n", "t.csv: needs 2 to 32 Mach numbers (got 1)", "one Mach number");
    refused("M \\ H_km,0\n1,1\n2,3\n", "t.csv:1: needs 2 to 32 altitudes (got 1)", "one altitude");
    refused("M,cx\n1,0.3x\n2,0.2\n", "t.csv:2: row 1, column 2: expected a number (got \"0.3x\")", "a cell not a number");
    refused("M,cx\n,0.3\n2,0.2\n", "t.csv:2: M[1]: expected a number (got \"\")", "an empty cell");
    refused("# nothing\n\n", "t.csv: no header line", "an empty file");
    refused("Mach,cx,more\n1,2\n", "t.csv:1: a table of M alone has 2 columns", "a 1-D header of 3 columns");
    refused("x,cx\n1,2\n", "t.csv:1: the header must start with M (got \"x\")", "a header not starting with M");
    refused("M \\ H_ft,1,2\n1,2,3\n", "t.csv:1: the altitude axis must be H_km or H_m (got \"M \\ H_ft\")",
            "an altitude in feet");
    char big[4096] = "M,cx\n";
    for (int i = 0; i < 33; i++) snprintf(big + strlen(big), sizeof big - strlen(big), "%d,0.3\n", i);
    refused(big, "t.csv:34: at most 32 Mach numbers", "33 Mach numbers");
    return tap_done();
}
