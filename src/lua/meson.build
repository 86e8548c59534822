# The Lua binding (filled by the Lua API work).
