-- A vehicle of your own with its own tables: a made-up hydrocarbon
-- scramjet (1200 kg, 400 kg of fuel) whose Isp table covers its own
-- envelope, M 5-10 and H 20-40 km (share/skipjet/examples/scramjet_isp.csv;
-- no thrust outside it: envelope "cutoff"), and whose drag coefficient is a
-- function of M (share/skipjet/examples/scramjet_cx.csv). Ten burns of 60 s
-- every 200 s from M 6.6 at 30 km, with the Cx table and with the constant
-- Cx = 0.25 it replaces: range, fuel, and the time outside each table.
-- usage: skipjet run scripts/examples/scramjet_tables.lua [OUTDIR]
--        (writes OUTDIR/scramjet_tables.png; default ./out)
local sj = require "skipjet"
local report = require "skipjet.report"
local out = arg and arg[1] or "out"
sj.mkdir(out)

local function data(name)
  return assert(sj.data_path("examples/" .. name), "examples/" .. name .. ": not found in $SKIPJET_DATA")
end

local schedule = {}
for i = 0, 9 do schedule[#schedule + 1] = { 200 * i, 200 * i + 60 } end
local scramjet = sj.scenario {
  name = "scramjet",
  vehicle = { mass = 1200, fuel = 400, diameter = 0.6, cx = 0.25, K = 3.0 },
  engine = { isp_table = data("scramjet_isp.csv"), envelope = "cutoff", capture = 0.3 },
  start = { H = 30000, V = 2000, theta = 0 },
  schedule = schedule,
}
local cases = {
  { "Cx(M) table", scramjet:with { vehicle = { cx_table = data("scramjet_cx.csv") } } },
  { "Cx = 0.25", scramjet },
}

local rows, trs, labels = {}, {}, {}
for _, c in ipairs(cases) do
  local tr = sj.simulate(c[2])
  local s = tr.summary
  trs[#trs + 1], labels[#labels + 1] = tr, c[1]
  rows[#rows + 1] = { case = c[1], range = s.range, fuel = s.fuel_used, H_max = s.H_max,
                      env = s.envelope.time, cx_out = s.cx_table and s.cx_table.outside_time or 0 }
end
report.table(rows, { "case", "range", { "fuel", "fuel [kg]", 1, "%.1f" }, "H_max",
                     { "env", "outside the Isp table [s]", 1, "%.0f" },
                     { "cx_out", "outside the Cx table [s]", 1, "%.0f" } },
             { title = "A made-up scramjet: Isp on M 5-10, H 20-40 km; 10 burns of 60 s" })
print("wrote " .. sj.plot(trs, { panels = { "L:H", "L:M" }, labels = labels, png = out .. "/scramjet_tables.png",
                                title = "A made-up scramjet with its own Isp and Cx tables" }))
