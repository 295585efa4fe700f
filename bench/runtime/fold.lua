-- Higher-order calls: a user-written left fold with a closure capturing k, over one 1e6 array.
local function fold_left(f, acc, t)
  for i = 1, #t do acc = f(acc, t[i]) end
  return acc
end

local data = {}
for i = 0, 999999 do data[#data + 1] = i end

local total = 0
for k = 1, 10 do
  total = total + fold_left(function(acc, x) return acc + k * x end, 0, data)
end
print(total)
