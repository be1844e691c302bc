-- force_miss.lua — wrk script: POST /force with all-distinct parameters, so
-- every request is a cache miss.  Each wrk thread gets its own id (setup);
-- the run id (the script argument after "--", default 0) keeps repeated runs
-- against the same daemon distinct too.  Thread t of run r walks the
-- separations 1e-6 m * (1 + ((r * 16 + t) * 4e6 + n) * 1e-10), n = 1, 2, ...:
-- the step (1e-10 relative) is far above the cache key's 12-significant-digit
-- rounding, so no two requests share a key (up to 4e6 requests per thread and
-- run), and separations stay within 1 um * (1 + 0.0064 (r + 1)) for up to 16
-- threads (a few percent for a handful of runs: same physics, no rupture).
local threads = 0
function setup(thread)
  thread:set("tid", threads)
  threads = threads + 1
end

function init(args)
  n = 0
  base = ((tonumber(args[1]) or 0) * 16 + tid) * 4000000
  hdr = { ["Content-Type"] = "application/json" }
end

function request()
  n = n + 1
  local sep = 1.0e-6 * (1 + (base + n) * 1e-10)
  local body = string.format(
    '{"radius_a":2.381e-3,"radius_b":1.588e-3,"separation":%.15g,' ..
    '"volume":1.32e-11,"contact_angle":20,"surface_tension":0.0206}', sep)
  return wrk.format("POST", "/force", hdr, body)
end
