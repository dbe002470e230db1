-- SPDX-License-Identifier: MIT
-- POST /v1/atmosphere with a 256-altitude body that differs on every request
-- (the first altitude counts up, per thread from its own offset): every
-- answer is a cache miss that computes and stores.
local rest = {}
for i = 1, 255 do rest[#rest + 1] = tostring(i * 40) end
local tail = table.concat(rest, ",")
local counter = 0
local offset = 0

function setup(thread)
  thread:set("offset", math.random(0, 1000000000))
end

function init(args)
  offset = offset or 0
end

function request()
  counter = counter + 1
  local first = string.format("%.6f", ((offset + counter) % 100000000) / 10000)
  local body = '{"altitude":[' .. first .. ',' .. tail .. ']}'
  return wrk.format("POST", "/v1/atmosphere", {["Content-Type"] = "application/json"}, body)
end
