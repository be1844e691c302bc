-- force_miss.lua — wrk script: POST /force with all-distinct parameters, so
-- every request is a cache miss.  Each wrk thread gets its own id (setup) and
-- walks its own separations; the step (1e-7 relative) is far above the cache
-- key's 12-significant-digit rounding, so no two requests share a key.
local threads = 0
function setup(thread)
  thread:set("tid", threads)
  threads = threads + 1
end

function init(args)
  n = 0
  run = tostring(os.time())
  hdr = { ["Content-Type"] = "application/json" }
end

function request()
  n = n + 1
  local sep = 1.0e-6 * (1 + (tid * 50000000 + n) * 1e-7)
  local body = string.format(
    '{"radius_a":2.381e-3,"radius_b":1.588e-3,"separation":%.15g,' ..
    '"volume":1.32e-11,"contact_angle":20,"surface_tension":0.0206}', sep)
  return wrk.format("POST", "/force", hdr, body)
end
