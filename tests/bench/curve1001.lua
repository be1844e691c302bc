-- curve1001.lua — wrk script: POST /curve with 1001 points (the same body
-- every time, so after the first request these are cache hits).
wrk.method = "POST"
wrk.headers["Content-Type"] = "application/json"
wrk.body = '{"radius_a":2.381e-3,"radius_b":1.588e-3,"volume":1.32e-11,' ..
           '"contact_angle":20,"surface_tension":0.0206,"points":1001}'
