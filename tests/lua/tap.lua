-- A minimal TAP producer for skipjet's Lua tests.
local T = { n = 0, failed = 0 }

function T.ok(cond, name)
  T.n = T.n + 1
  if not cond then T.failed = T.failed + 1 end
  io.write(cond and "ok " or "not ok ", T.n, " - ", name or "", "\n")
  io.flush()
  return cond
end

function T.diag(...) io.write("# ", table.concat({ ... }, " "), "\n") end

function T.skip(name, why)
  T.n = T.n + 1
  io.write("ok ", T.n, " - ", name, " # SKIP ", why, "\n")
end

function T.close(got, want, rtol, name)
  local scale = math.abs(want) > 0 and math.abs(want) or 1
  local ok = type(got) == "number" and math.abs(got - want) / scale <= rtol
  return T.ok(ok, ("%s: got %s want %s (rtol %g)"):format(name, tostring(got), tostring(want), rtol))
end

-- fn must raise an error whose message contains `plain` (a plain substring)
function T.raises(fn, plain, name)
  local ok, err = pcall(fn)
  err = tostring(err)
  local good = not ok and err:find(plain, 1, true) ~= nil
  if not good then T.diag("expected an error containing: " .. plain, "got: " .. (ok and "no error" or err)) end
  return T.ok(good, (name or plain) .. (ok and "" or (" -> " .. err:gsub("\n.*", ""))))
end

-- A fresh temporary folder (with the given subfolders) and a function
-- write(name, text) that writes a file there and returns its path.
function T.tmpdir(...)
  local dir = os.tmpname()
  os.remove(dir)
  local mk = "mkdir -p '" .. dir .. "'"
  for _, sub in ipairs { ... } do mk = mk .. " '" .. dir .. "/" .. sub .. "'" end
  assert(os.execute(mk))
  return dir, function(name, text)
    local fh = assert(io.open(dir .. "/" .. name, "w"))
    fh:write(text)
    fh:close()
    return dir .. "/" .. name
  end
end

function T.done()
  io.write("1..", T.n, "\n")
  os.exit(T.failed == 0 and 0 or 1)
end

return T
