-- Allocation: build a 1e6-element sequence, map +1 over it into a new one, sum it; 5 times.
-- Tables are Lua's natural counterpart of a list here.
local function build(n)
  local t = {}
  for i = 0, n - 1 do t[#t + 1] = i end
  return t
end

local function map(f, t)
  local r = {}
  for i = 1, #t do r[i] = f(t[i]) end
  return r
end

local function sum(t)
  local s = 0
  for i = 1, #t do s = s + t[i] end
  return s
end

local function inc(x) return x + 1 end

local total = 0
for _ = 1, 5 do total = total + sum(map(inc, build(1000000))) end
print(total)
