-- force_hit.lua — wrk script: the same POST /force every time (cache hits).
wrk.method = "POST"
wrk.headers["Content-Type"] = "application/json"
wrk.body = '{"radius_a":2.381e-3,"radius_b":1.588e-3,"separation":1e-5,' ..
           '"volume":1.32e-11,"contact_angle":20,"surface_tension":0.0206}'
