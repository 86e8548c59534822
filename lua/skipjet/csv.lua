--- CSV as every skipjet writer writes it (sj.csv, or require "skipjet.csv"):
-- RFC 4180 quoting (a cell with a comma, a double quote, CR or LF is put
-- in double quotes, its quotes doubled), numbers with 10 significant
-- digits (integers whole), nil as an empty cell, "\n" line ends, and the
-- file written whole or not at all (sj.write_file).
local sj = require "skipjet"

local M = {}

--- One cell as text.
function M.field(v)
  local t = type(v)
  if t == "number" then
    return math.type(v) == "integer" and tostring(v) or ("%.10g"):format(v)
  elseif v == nil then
    return ""
  end
  local s = tostring(v)
  if s:find('[,"\r\n]') then s = '"' .. s:gsub('"', '""') .. '"' end
  return s
end

--- One line (without its line end) from a list of n cells; n defaults to
-- #cells (give it when cells may hold nil).
function M.line(cells, n)
  local out = {}
  for i = 1, n or #cells do out[i] = M.field(cells[i]) end
  return table.concat(out, ",")
end

--- Writes path: a header line of column names, then one line per row. A
-- row is a list of cells in the header's order, or a table keyed by the
-- column names. Returns the number of rows.
function M.write(path, header, rows)
  if type(header) ~= "table" then error("csv.write: header must be a list of column names", 2) end
  if type(rows) ~= "table" then error("csv.write: rows must be a list", 2) end
  local n = #header
  local out = { M.line(header, n), "\n" }
  for i, r in ipairs(rows) do
    if type(r) ~= "table" then error(("csv.write: row %d must be a table (got %s)"):format(i, type(r)), 2) end
    local cells, keyed = r, false
    for j = 1, n do
      if r[header[j]] ~= nil then keyed = true break end
    end
    if keyed then
      cells = {}
      for j = 1, n do cells[j] = r[header[j]] end
    end
    out[#out + 1] = M.line(cells, n)
    out[#out + 1] = "\n"
  end
  local ok, err = pcall(sj.write_file, path, out)
  if not ok then error("csv.write: " .. (tostring(err):gsub("^.-write_file: ", "")), 2) end
  return #rows
end

return M
