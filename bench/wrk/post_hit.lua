-- SPDX-License-Identifier: MIT
-- POST /v1/atmosphere with the same 256-altitude body every time: after the
-- first request every answer is a cache hit.
local altitudes = {}
for i = 0, 255 do altitudes[#altitudes + 1] = tostring(i * 40) end
wrk.method = "POST"
wrk.path = "/v1/atmosphere"
wrk.headers["Content-Type"] = "application/json"
wrk.body = '{"altitude":[' .. table.concat(altitudes, ",") .. ']}'
