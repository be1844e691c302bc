openapi: "3.1.0"
info:
  title: "pendulard — capillary bridge forces between two spheres"
  version: "1.0.0"
  description: |-
    pendulard serves libpendular over HTTP/JSON: capillary (liquid-bridge) forces between two spheres in the pendular regime, for non-perfectly wettable particles (the toroidal approximation of the seed paper, and the other models registered in the library).

    Units: SI everywhere (m, m^3, N, N/m, Pa), angles in degrees. Force is attractive-positive; pressure_difference is p_liquid - p_gas (negative: suction). The caller's a/b labels are kept in every output.

    Errors: every error body is {"error": {"code", "message", "field"?}}. 400 invalid_json | unknown_field | missing_field | wrong_type | invalid_input; 404 not_found; 405 method_not_allowed (with Allow); 413 payload_too_large (body over 64 KiB); 415 unsupported_media_type; 422 no_bridge | not_converged | bad_function | not_supported | over_budget (the computation passed its compute budget: the request's budget, at most --max-request-seconds); 503 shutting_down (with Retry-After: the daemon was stopped while this computed) | busy (with Retry-After: the replies waiting to be sent fill the daemon's --reply-memory); 501 not_implemented (a Transfer-Encoding other than chunked). Nothing a client sends yields a 5xx; 500 internal_error means a server fault.

    Cache: results are cached in SQLite by their NORMALISED parameters. The library normalises the case (larger sphere first, lengths / R_max, volume / R_max^3); r, d*, V*, theta_a, theta_b are then rounded to 12 significant digits (-0.0 taken as +0.0) and the solve runs on the rounded values, so a request whose every length is multiplied by k, its volume by k^3 and sigma by s is a cache hit (cached: true) and its F* is bit-identical to the first answer and to a fresh solve. Exchanging the labels a and b (with their angles) is a hit too. The key also holds the model, the rupture criterion, tolerance, increments and the solver version; curves add the normalised range, points and spacing. Two requests whose normalised values differ only beyond the 12th digit share one answer (relative differences of 1e-12, far below the model's accuracy); two whose last-bit noise straddles a rounding boundary merely miss. At r = 1 exactly, exchanging the labels is a different key (still the same answer). The X-Cache response header says hit or miss.
  license:
    name: MIT
    identifier: MIT
servers:
  -
    url: /
    description: the daemon (or the nginx in front of it) that served this document
  -
    url: "http://{host}:{port}"
    description: "a pendulard of your choice (the defaults: the loopback one of make run)"
    variables:
      host:
        default: "127.0.0.1"
      port:
        default: "8080"
security: []
paths:
  /force:
    options:
      operationId: preflight_force
      summary: CORS preflight of /force
      description: "Answered by the daemon for every known path, with or without --cors-origin; a browser sends it before a cross-origin request."
      responses:
        "204":
          "$ref": "#/components/responses/Preflight"
        "413":
          "$ref": "#/components/responses/PreflightTooLarge"
    post:
      operationId: force
      summary: One capillary force
      description: "Validate, normalise, look the canonical key up in the cache, solve on a miss, rescale into the caller's units and labels. With Accept: text/csv the result is one CSV row under a header (what `pendular force --format csv` prints)."
      requestBody:
        required: true
        content:
          application/json:
            schema:
              "$ref": "#/components/schemas/ForceRequest"
            examples:
              force_basic:
                summary: "The paper's section 5 spheres (R_A = 2.381 mm, R_B = 1.588 mm), theta = 20 deg, 10 um gap"
                value:
                  radius_a: 0.002381
                  radius_b: 0.001588
                  separation: 1.0e-05
                  volume: 1.32e-11
                  contact_angle: 20
                  surface_tension: 0.0206
              force_two_angles:
                summary: "Different angles per sphere; b is the larger sphere (normalised.swapped); Newton method; the model's own rupture limit"
                value:
                  radius_a: 1.9e-05
                  radius_b: 3.5e-05
                  separation: 2.0e-07
                  volume: 1.2e-18
                  contact_angle_a: 10
                  contact_angle_b: 25
                  surface_tension: 0.0275
                  model: toroidal-newton
                  rupture: model
                  increments: 8
              force_ruptured:
                summary: "A gap beyond the Lian rupture distance: force 0, ruptured true"
                value:
                  radius_a: 0.001
                  radius_b: 0.001
                  separation: 0.0005
                  volume: 1.0e-12
                  contact_angle: 10
                  surface_tension: 0.072
      responses:
        "200":
          description: The force.
          headers:
            X-Cache:
              "$ref": "#/components/headers/X-Cache"
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/ForceResponse"
              examples:
                force_basic:
                  summary: "The paper's section 5 spheres (R_A = 2.381 mm, R_B = 1.588 mm), theta = 20 deg, 10 um gap"
                  value:
                    force: 0.00018153910559875824
                    force_normalised: 1.178131323647319
                    force_tension: 4.194249653263965e-05
                    force_pressure: 0.0001395966090661186
                    pressure_difference: -423.16585663063796
                    ruptured: false
                    status: ok
                    rupture_distance: 0.00027758106610091266
                    rupture_criterion: lian
                    filling_angle_a: 8.362063298418208
                    filling_angle_b: 12.49721807455771
                    neck_radius: 0.00032404639071768356
                    meridian_radius: 4.2322650513270176e-05
                    centre_x: 0.0023929295888230357
                    centre_y: 0.0003663690412309537
                    model: toroidal
                    error_bound: 0.0741
                    cached: false
                    normalised:
                      radius_ratio: 0.666946661067
                      separation: 0.00419991600168
                      volume: 0.000977902924651
                      contact_angle_a: 20.0
                      contact_angle_b: 20.0
                      swapped: false
                    solver:
                      iterations: 8
                      residual: 1.3322676295501878e-15
                force_two_angles:
                  summary: "Different angles per sphere; b is the larger sphere (normalised.swapped); Newton method; the model's own rupture limit"
                  value:
                    force: 1.0289350815355943e-06
                    force_normalised: 0.340280736305563
                    force_tension: 2.1677374164570422e-07
                    force_pressure: 8.121613398898899e-07
                    pressure_difference: -164249.56064831637
                    ruptured: false
                    status: ok
                    rupture_distance: 2.767908962743101e-06
                    rupture_criterion: model
                    filling_angle_a: 4.123542041653794
                    filling_angle_b: 2.1856198542106635
                    neck_radius: 1.2545677278341555e-06
                    meridian_radius: 1.4771488192888567e-07
                    centre_x: 1.909406483923588e-05
                    centre_y: 1.4022826097630412e-06
                    model: toroidal-newton
                    error_bound: 0.0608
                    cached: false
                    normalised:
                      radius_ratio: 0.542857142857
                      separation: 0.00571428571429
                      volume: 2.79883381924e-05
                      contact_angle_a: 25.0
                      contact_angle_b: 10.0
                      swapped: true
                    solver:
                      iterations: 32
                      residual: 4.8600300308932975e-14
                force_ruptured:
                  summary: "A gap beyond the Lian rupture distance: force 0, ruptured true"
                  value:
                    force: 0.0
                    force_normalised: 0.0
                    force_tension: 0.0
                    force_pressure: 0.0
                    pressure_difference: 0.0
                    ruptured: true
                    status: ruptured
                    rupture_distance: 0.00010872664625997165
                    rupture_criterion: lian
                    filling_angle_a: 0.0
                    filling_angle_b: 0.0
                    neck_radius: 0.0
                    meridian_radius: 0.0
                    centre_x: 0.0
                    centre_y: 0.0
                    model: toroidal
                    error_bound: null
                    cached: false
                    normalised:
                      radius_ratio: 1.0
                      separation: 0.5
                      volume: 0.001
                      contact_angle_a: 10.0
                      contact_angle_b: 10.0
                      swapped: false
                    solver:
                      iterations: 0
                      residual: 0.0
            text/csv:
              schema:
                type: string
              example: |
                force,force_normalised,ruptured,rupture_distance,filling_angle_a,filling_angle_b,neck_radius,status,error_code,error_field,error_message
                0.00014541653891460298,0.94370730155698723,false,0.00027758106610091554,7.6193724202115058,11.375259959723229,0.00029226073857327212,ok,,,
        "400":
          description: Malformed JSON (invalid_json), an unknown field (unknown_field), a missing one (missing_field), a mistyped one (wrong_type) or an out-of-range value (invalid_input, with field).
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/Error"
              examples:
                error_unknown_field:
                  summary: A typo in a field name is rejected by name
                  value:
                    error:
                      code: unknown_field
                      message: "unknown field \"volumne\""
                      field: volumne
                error_out_of_range:
                  summary: An out-of-range value names its field
                  value:
                    error:
                      code: invalid_input
                      message: "volume must be a finite number > 0 m^3"
                      field: volume
        "405":
          description: "Wrong method; the Allow header lists the right one."
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/Error"
        "413":
          description: Body over 65536 bytes (payload_too_large).
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/Error"
        "415":
          description: Content-Type is not application/json (unsupported_media_type).
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/Error"
              examples:
                error_media_type:
                  summary: A body that is not declared as JSON (415)
                  value:
                    error:
                      code: unsupported_media_type
                      message: Content-Type must be application/json (got text/plain)
        "422":
          description: "A valid case the solver cannot do: no_bridge (the model admits no bridge of this volume at this separation), not_converged (iteration cap), bad_function (a non-finite value inside a solve), not_supported (e.g. rupture \"model\" for a model without its own limit), over_budget (stopped at its compute budget; field budget)."
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/Error"
              examples:
                error_no_bridge:
                  summary: "The model admits no bridge for this case (422): a drop on one hydrophobic sphere (150 deg) too small to reach the other"
                  value:
                    error:
                      code: no_bridge
                      message: "the volume is too small for this separation: the bridge's meniscus would reach the axis (beyond the existence limit)"
                      field: volume
        "404":
          description: "Unknown path (not_found); applies to every path not listed here."
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/Error"
              examples:
                error_not_found:
                  summary: An unknown path (404)
                  value:
                    error:
                      code: not_found
                      message: no such endpoint
  /curve:
    options:
      operationId: preflight_curve
      summary: CORS preflight of /curve
      description: "Answered by the daemon for every known path, with or without --cors-origin; a browser sends it before a cross-origin request."
      responses:
        "204":
          "$ref": "#/components/responses/Preflight"
        "413":
          "$ref": "#/components/responses/PreflightTooLarge"
    post:
      operationId: curve
      summary: Force against separation
      description: "The same case fields as /force without separation, plus the range. Each point is warm-started from the previous one. With Accept: text/csv the points come as CSV (header row separation,force,force_normalised,ruptured,status; a failed point has empty forces; under model auto two more columns, model and error_bound, the choice per point). Motion \"cycle\" answers a CycleResponse (its CSV: a first column branch, approach rows then retract rows; the work of rupture is in the JSON only)."
      requestBody:
        required: true
        content:
          application/json:
            schema:
              "$ref": "#/components/schemas/CurveRequest"
            examples:
              curve_basic:
                summary: Five points from contact to the rupture distance
                value:
                  radius_a: 0.002381
                  radius_b: 0.001588
                  volume: 1.32e-11
                  contact_angle: 20
                  surface_tension: 0.0206
                  points: 5
              curve_log:
                summary: Log-spaced points over an explicit range
                value:
                  radius_a: 0.001
                  radius_b: 0.0005
                  volume: 1.0e-12
                  contact_angle: 30
                  surface_tension: 0.072
                  separation_min: 1.0e-07
                  separation_max: 0.0001
                  points: 4
                  spacing: log
      responses:
        "200":
          description: The curve.
          headers:
            X-Cache:
              "$ref": "#/components/headers/X-Cache"
          content:
            application/json:
              schema:
                oneOf:
                  -
                    "$ref": "#/components/schemas/CurveResponse"
                  -
                    "$ref": "#/components/schemas/CycleResponse"
              examples:
                curve_basic:
                  summary: Five points from contact to the rupture distance
                  value:
                    points:
                      -
                        separation: 0
                        force: 0.0002090074882097097
                        force_normalised: 1.356392430845991
                        ruptured: false
                        status: ok
                      -
                        separation: 6.939526652522817e-05
                        force: 6.716167390297226e-05
                        force_normalised: 0.43585800157329596
                        ruptured: false
                        status: ok
                      -
                        separation: 0.00013879053305045633
                        force: 2.7507315943803146e-05
                        force_normalised: 0.17851377220335646
                        ruptured: false
                        status: ok
                      -
                        separation: 0.00020818579957568447
                        force: 1.512378699647963e-05
                        force_normalised: 0.09814858971545211
                        ruptured: false
                        status: ok
                      -
                        separation: 0.00027758106610091266
                        force: 9.641978822813478e-06
                        force_normalised: 0.06257339010035512
                        ruptured: false
                        status: ok
                    rupture_distance: 0.00027758106610091266
                    rupture_criterion: lian
                    model: toroidal
                    normalised:
                      radius_ratio: 0.666946661067
                      volume: 0.000977902924651
                      contact_angle_a: 20
                      contact_angle_b: 20
                      swapped: false
                      rupture_distance: 0.11658171612806076
                    cached: false
                curve_log:
                  summary: Log-spaced points over an explicit range
                  value:
                    points:
                      -
                        separation: 1.0000000000000001e-07
                        force: 0.00022825397095206643
                        force_normalised: 1.0091041043715352
                        ruptured: false
                        status: ok
                      -
                        separation: 9.999999999999997e-07
                        force: 0.00022278745597449583
                        force_normalised: 0.984936802144695
                        ruptured: false
                        status: ok
                      -
                        separation: 9.999999999999999e-06
                        force: 0.00016831687020152662
                        force_normalised: 0.7441239416202752
                        ruptured: false
                        status: ok
                      -
                        separation: 0.0001
                        force: 1.8242371146318203e-05
                        force_normalised: 0.08064898726815298
                        ruptured: false
                        status: ok
                    rupture_distance: 0.00012617993877991494
                    rupture_criterion: lian
                    model: toroidal
                    normalised:
                      radius_ratio: 0.5
                      volume: 0.001
                      contact_angle_a: 30
                      contact_angle_b: 30
                      swapped: false
                      rupture_distance: 0.12617993877991493
                    cached: false
            text/csv:
              schema:
                type: string
              example: |
                separation,force,force_normalised,ruptured,status
                0,0.00020900748820970971,1.3563924308459909,false,ok
                6.9395266525228166e-05,6.7161673902972247e-05,0.43585800157329591,false,ok
        "400":
          description: Malformed JSON (invalid_json), an unknown field (unknown_field), a missing one (missing_field), a mistyped one (wrong_type) or an out-of-range value (invalid_input, with field).
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/Error"
              examples:
                error_unknown_field:
                  summary: A typo in a field name is rejected by name
                  value:
                    error:
                      code: unknown_field
                      message: "unknown field \"volumne\""
                      field: volumne
                error_out_of_range:
                  summary: An out-of-range value names its field
                  value:
                    error:
                      code: invalid_input
                      message: "volume must be a finite number > 0 m^3"
                      field: volume
        "405":
          description: "Wrong method; the Allow header lists the right one."
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/Error"
        "413":
          description: Body over 65536 bytes (payload_too_large).
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/Error"
        "415":
          description: Content-Type is not application/json (unsupported_media_type).
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/Error"
              examples:
                error_media_type:
                  summary: A body that is not declared as JSON (415)
                  value:
                    error:
                      code: unsupported_media_type
                      message: Content-Type must be application/json (got text/plain)
        "422":
          description: "A valid case the solver cannot do: no_bridge (the model admits no bridge of this volume at this separation), not_converged (iteration cap), bad_function (a non-finite value inside a solve), not_supported (e.g. rupture \"model\" for a model without its own limit), over_budget (stopped at its compute budget; field budget)."
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/Error"
              examples:
                error_no_bridge:
                  summary: "The model admits no bridge for this case (422): a drop on one hydrophobic sphere (150 deg) too small to reach the other"
                  value:
                    error:
                      code: no_bridge
                      message: "the volume is too small for this separation: the bridge's meniscus would reach the axis (beyond the existence limit)"
                      field: volume
  /health:
    options:
      operationId: preflight_health
      summary: CORS preflight of /health
      description: "Answered by the daemon for every known path, with or without --cors-origin; a browser sends it before a cross-origin request."
      responses:
        "204":
          "$ref": "#/components/responses/Preflight"
        "413":
          "$ref": "#/components/responses/PreflightTooLarge"
    get:
      operationId: health
      summary: Liveness and versions
      responses:
        "200":
          description: Alive.
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/Health"
              examples:
                health:
                  summary: Liveness
                  value:
                    status: ok
                    version: "1.0.0"
                    solver_version: 1
                    cache: true
                    cache_problem: null
                    models:
                      - toroidal
                      - toroidal-newton
                      - young-laplace
                      - willett
                      - rabinovich
        "405":
          description: "Wrong method; the Allow header lists the right one."
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/Error"
  /openapi.json:
    options:
      operationId: preflight_openapi
      summary: CORS preflight of /openapi.json
      description: "Answered by the daemon for every known path, with or without --cors-origin; a browser sends it before a cross-origin request."
      responses:
        "204":
          "$ref": "#/components/responses/Preflight"
        "413":
          "$ref": "#/components/responses/PreflightTooLarge"
    get:
      operationId: openapi
      summary: This document, as JSON
      responses:
        "200":
          description: The OpenAPI 3.1 document.
          content:
            application/json:
              schema:
                type: object
        "405":
          description: "Wrong method; the Allow header lists the right one."
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/Error"
  /metrics:
    options:
      operationId: preflight_metrics
      summary: CORS preflight of /metrics
      description: "Answered by the daemon for every known path, with or without --cors-origin; a browser sends it before a cross-origin request."
      responses:
        "204":
          "$ref": "#/components/responses/Preflight"
        "413":
          "$ref": "#/components/responses/PreflightTooLarge"
    get:
      operationId: metrics
      summary: Prometheus metrics
      description: "Text exposition format: pendulard_requests_total{endpoint,status}, pendulard_cache_enabled, pendulard_cache_hits_total, pendulard_cache_misses_total, pendulard_cache_stored_total, pendulard_cache_dropped_total, pendulard_cache_errors_total, and the histogram pendulard_solve_seconds (cache misses only)."
      responses:
        "200":
          description: Metrics.
          content:
            text/plain:
              schema:
                type: string
        "405":
          description: "Wrong method; the Allow header lists the right one."
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/Error"
  /:
    options:
      operationId: preflight_page
      summary: CORS preflight of /
      description: "Answered by the daemon for every known path, with or without --cors-origin; a browser sends it before a cross-origin request."
      responses:
        "204":
          "$ref": "#/components/responses/Preflight"
        "413":
          "$ref": "#/components/responses/PreflightTooLarge"
    get:
      operationId: page
      summary: The web page
      description: "One self-contained HTML page (no file fetched from elsewhere, works offline): a form for every input with units, the models to compare, an SVG plot of POST /curve (force against separation, one line per model, rupture marked, linear or log axes), a CSV download and the daemon's error message for a bad input."
      responses:
        "200":
          description: The page.
          content:
            text/html:
              schema:
                type: string
        "405":
          description: "Wrong method; the Allow header lists the right one."
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/Error"
  /scene:
    options:
      operationId: preflight_scene
      summary: CORS preflight of /scene
      description: "Answered by the daemon for every known path, with or without --cors-origin; a browser sends it before a cross-origin request."
      responses:
        "204":
          "$ref": "#/components/responses/Preflight"
        "413":
          "$ref": "#/components/responses/PreflightTooLarge"
    post:
      operationId: scene
      summary: The bridges and net forces of an assembly of spheres
      description: "Pairs by a uniform cell grid, bridges solved on all cores through the same cache as /force (a bridge equals /force for the same pair), net force per particle. With Accept: text/csv the bridges come as CSV (a,b,separation,contact,force_x,force_y,force_z[,force_viscous_x..z][,model,error_bound under model auto],ruptured)."
      requestBody:
        required: true
        content:
          application/json:
            schema:
              "$ref": "#/components/schemas/SceneRequest"
            examples:
              scene_basic:
                summary: Four spheres, a bridge wherever one reaches
                value:
                  surface_tension: 0.072
                  contact_angle: 20
                  volume_per_bridge: 1.0e-12
                  particles:
                    -
                      id: 1
                      position:
                        - 0
                        - 0
                        - 0
                      radius: 0.001
                    -
                      id: 2
                      position:
                        - 0.00205
                        - 0
                        - 0
                      radius: 0.001
                    -
                      id: 3
                      position:
                        - 0
                        - 0.00202
                        - 0
                      radius: 0.001
                    -
                      id: 4
                      position:
                        - 0
                        - 0
                        - 0.005
                      radius: 0.001
      responses:
        "200":
          description: The solved scene.
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/SceneResponse"
              examples:
                scene_basic:
                  summary: Four spheres, a bridge wherever one reaches
                  value:
                    bridges:
                      -
                        a: 1
                        b: 2
                        separation: 5.000000000000013e-05
                        contact: false
                        force:
                          - 5.317505057019371e-05
                          - 0
                          - 0
                        ruptured: false
                      -
                        a: 1
                        b: 3
                        separation: 2.0000000000000052e-05
                        contact: false
                        force:
                          - 0
                          - 0.00016191731979475817
                          - 0
                        ruptured: false
                    particles:
                      -
                        id: 1
                        force:
                          - 5.317505057019371e-05
                          - 0.00016191731979475817
                          - 0
                      -
                        id: 2
                        force:
                          - -5.317505057019371e-05
                          - 0
                          - 0
                      -
                        id: 3
                        force:
                          - 0
                          - -0.00016191731979475817
                          - 0
                      -
                        id: 4
                        force:
                          - 0
                          - 0
                          - 0
                    counts:
                      particles: 4
                      pairs_examined: 3
                      bridges: 2
                      bridges_solved: 2
                      cache_hits: 0
                    effects:
                      - capillary
                      - wetting
                      - rupture
                    model: toroidal
                    rupture_criterion: lian
                    time_seconds: 0.0004
            text/csv:
              schema:
                type: string
        "400":
          description: "Malformed JSON, an unknown, missing or mistyped field, a bad value, a duplicate id, or more particles than the limit; field names the element (e.g. particles[17].radius)."
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/Error"
        "413":
          description: Body over the scene limit (payload_too_large).
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/Error"
        "415":
          description: Content-Type is not application/json.
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/Error"
        "422":
          description: "A bridge the model cannot do, or rupture \"model\" with a model that has no limit of its own (not_supported)."
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/Error"
  /models:
    options:
      operationId: preflight_models
      summary: CORS preflight of /models
      description: "Answered by the daemon for every known path, with or without --cors-origin; a browser sends it before a cross-origin request."
      responses:
        "204":
          "$ref": "#/components/responses/Preflight"
        "413":
          "$ref": "#/components/responses/PreflightTooLarge"
    get:
      operationId: models
      summary: "Every model: what it covers, its cost and its error"
      description: "For each model of the build: its name, the domain it covers, whether model \"auto\" may choose it, and the figures of the run that produced the shipped error bounds (tests/bench/bounds.c via `make bounds`: fresh random cases against young-laplace at 1e-10): median time per force, median and largest relative error in F, cases, and the number of regions with an established bound. Models without figures (auto) have figures null."
      responses:
        "200":
          description: The models.
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/Models"
        "405":
          description: "Wrong method; the Allow header lists the right one."
          content:
            application/json:
              schema:
                "$ref": "#/components/schemas/Error"
components:
  schemas:
    ForceRequest:
      type: object
      description: One physical case. Unknown fields are rejected (400 unknown_field).
      additionalProperties: false
      properties:
        separation:
          type: number
          description: "Surface-to-surface gap, m, in [0, 1e12]."
          examples:
            - 1.0e-05
          minimum: 0
          maximum: 1000000000000.0
        radius_a:
          type: number
          description: "Radius of sphere a, m, in [1e-12, 1e12]. Either sphere may be the larger; outputs keep these labels. The radius ratio R_min/R_max must be >= 1e-3."
          examples:
            - 0.002381
          minimum: 1.0e-12
          maximum: 1000000000000.0
        radius_b:
          type: number
          description: "Radius of sphere b, m, in [1e-12, 1e12]."
          examples:
            - 0.001588
          minimum: 1.0e-12
          maximum: 1000000000000.0
        volume:
          type: number
          description: "Liquid volume of the bridge, m^3. V/R_max^3 must lie in [1e-15, 1]."
          examples:
            - 1.32e-11
          exclusiveMinimum: 0
        contact_angle:
          type: number
          description: "Contact angle on both spheres, degrees, 0 <= theta < 180. Give this OR both contact_angle_a and contact_angle_b."
          minimum: 0
          exclusiveMaximum: 180
        contact_angle_a:
          type: number
          description: "Contact angle on sphere a, degrees, 0 <= theta < 180 (with contact_angle_b)."
          minimum: 0
          exclusiveMaximum: 180
        contact_angle_b:
          type: number
          description: "Contact angle on sphere b, degrees, 0 <= theta < 180 (with contact_angle_a)."
          minimum: 0
          exclusiveMaximum: 180
        surface_tension:
          type: number
          description: "Surface tension of the liquid, N/m, in [1e-12, 1e12]. It only scales the result (not part of the cache key)."
          examples:
            - 0.0206
          minimum: 1.0e-12
          maximum: 1000000000000.0
        model:
          type: string
          default: toroidal
          description: "Physics model, by name: any model of the running build (GET /health lists them; e.g. \"toroidal\", \"toroidal-newton\", \"young-laplace\", \"willett\", \"rabinovich\"). An unknown name is a 400 whose message lists the known ones."
        rupture:
          type: string
          enum:
            - lian
            - model
            - willett
          default: lian
          description: "Rupture criterion: \"lian\" (Lian et al. 1993, D_rup = (1 + theta_mean/2) V^(1/3), theta_mean the mean angle in radians), \"model\" (the model's own existence limit; a model without one gives 422 not_supported) or \"willett\" (Willett et al. 2000 eq. 15, S_c = (1 + theta_mean/2)(v^(1/3) + 0.1 v^(2/3)) R with R = 2 R_a R_b/(R_a + R_b) and v = V/R^3). Beyond the rupture distance the force is 0 and ruptured is true."
        tolerance:
          type: number
          description: "Relative tolerance of the solve, in (0, 0.01]. Omitted or 0: the model's default (1e-13 for toroidal, 1e-12 for toroidal-newton). Part of the cache key."
          exclusiveMinimum: 0
          maximum: 0.01
        budget:
          type: number
          description: "Compute budget of this request, seconds, at most the daemon's --max-request-seconds (default 5), which is also the budget when this is absent or 0. Past it the computation stops: 422 over_budget, field budget. Not part of the cache key."
          exclusiveMinimum: 0
          maximum: 86400
        increments:
          type: integer
          description: "toroidal-newton: number of contact-angle continuation steps, 1 to 1000; omitted or 0: 8. Part of the cache key."
          minimum: 1
          maximum: 1000
        max_error:
          type: number
          description: "Model \"auto\": the largest relative error in F allowed, against the exact meniscus, in (0, 1]; auto answers with the cheapest model whose error bound for the case is within it (the reply's model names it). Omitted or 0: the toroidal model's bound for the case's region (GET /models). Part of the cache key."
          exclusiveMinimum: 0
          maximum: 1
        contact_angle_receding:
          type: number
          description: "Receding contact angle on both spheres, degrees, 0 <= theta < 180, used when motion is \"retract\" (hysteresis). Give this OR contact_angle_receding_a / _b."
          minimum: 0
          exclusiveMaximum: 180
        contact_angle_receding_a:
          type: number
          description: "Receding contact angle on sphere a, degrees, 0 <= theta < 180; used when motion is \"retract\" (hysteresis). Omitted or -1: the contact angle."
          minimum: 0
          exclusiveMaximum: 180
        contact_angle_receding_b:
          type: number
          description: "Receding contact angle on sphere b, degrees, 0 <= theta < 180; used when motion is \"retract\" (hysteresis). Omitted or -1: the contact angle."
          minimum: 0
          exclusiveMaximum: 180
        motion:
          type: string
          enum:
            - none
            - approach
            - retract
            - cycle
          default: none
          description: "How the pair moves (hysteresis): \"approach\" solves with the contact angles (advancing), \"retract\" with the receding ones; \"none\" (default): static, the contact angles. With \"approach\" or \"retract\" the response lists the effect \"hysteresis\". \"cycle\" is for /curve only (here: 400 invalid_input naming motion)."
        viscosity:
          type: number
          description: "Liquid viscosity, Pa s, in [0, 1e6]. > 0 adds the normal viscous force of the bridge (Pitois, Moucheront & Chateau 2000) as force_viscous and force_total, and the effect \"viscous\". Not in the cache key: the capillary part of a request that differs only in viscosity or velocity is a cache hit."
          default: 0
          minimum: 0
          maximum: 1000000.0
        relative_velocity:
          type: number
          description: "Rate at which the gap grows, m/s, in [-1e6, 1e6] (negative: approach), for the viscous force. The viscous force is attractive-positive, with the sign of this velocity: it always opposes the motion."
          default: 0
          minimum: -1000000.0
          maximum: 1000000.0
        min_gap:
          type: number
          description: "Floor of the gap in the viscous force, m, in [0, 1e12]; 0 or omitted: R*/100 with R* = R_a R_b/(R_a + R_b) (as DEM codes floor lubrication forces)."
          default: 0
          minimum: 0
          maximum: 1000000000000.0
      required:
        - radius_a
        - radius_b
        - separation
        - volume
        - surface_tension
      oneOf:
        -
          required:
            - contact_angle
        -
          required:
            - contact_angle_a
            - contact_angle_b
    CurveRequest:
      type: object
      description: A physical case without separation, and the range of the curve.
      additionalProperties: false
      properties:
        radius_a:
          type: number
          description: "Radius of sphere a, m, in [1e-12, 1e12]. Either sphere may be the larger; outputs keep these labels. The radius ratio R_min/R_max must be >= 1e-3."
          examples:
            - 0.002381
          minimum: 1.0e-12
          maximum: 1000000000000.0
        radius_b:
          type: number
          description: "Radius of sphere b, m, in [1e-12, 1e12]."
          examples:
            - 0.001588
          minimum: 1.0e-12
          maximum: 1000000000000.0
        volume:
          type: number
          description: "Liquid volume of the bridge, m^3. V/R_max^3 must lie in [1e-15, 1]."
          examples:
            - 1.32e-11
          exclusiveMinimum: 0
        contact_angle:
          type: number
          description: "Contact angle on both spheres, degrees, 0 <= theta < 180. Give this OR both contact_angle_a and contact_angle_b."
          minimum: 0
          exclusiveMaximum: 180
        contact_angle_a:
          type: number
          description: "Contact angle on sphere a, degrees, 0 <= theta < 180 (with contact_angle_b)."
          minimum: 0
          exclusiveMaximum: 180
        contact_angle_b:
          type: number
          description: "Contact angle on sphere b, degrees, 0 <= theta < 180 (with contact_angle_a)."
          minimum: 0
          exclusiveMaximum: 180
        surface_tension:
          type: number
          description: "Surface tension of the liquid, N/m, in [1e-12, 1e12]. It only scales the result (not part of the cache key)."
          examples:
            - 0.0206
          minimum: 1.0e-12
          maximum: 1000000000000.0
        model:
          type: string
          default: toroidal
          description: "Physics model, by name: any model of the running build (GET /health lists them; e.g. \"toroidal\", \"toroidal-newton\", \"young-laplace\", \"willett\", \"rabinovich\"). An unknown name is a 400 whose message lists the known ones."
        rupture:
          type: string
          enum:
            - lian
            - model
            - willett
          default: lian
          description: "Rupture criterion: \"lian\" (Lian et al. 1993, D_rup = (1 + theta_mean/2) V^(1/3), theta_mean the mean angle in radians), \"model\" (the model's own existence limit; a model without one gives 422 not_supported) or \"willett\" (Willett et al. 2000 eq. 15, S_c = (1 + theta_mean/2)(v^(1/3) + 0.1 v^(2/3)) R with R = 2 R_a R_b/(R_a + R_b) and v = V/R^3). Beyond the rupture distance the force is 0 and ruptured is true."
        tolerance:
          type: number
          description: "Relative tolerance of the solve, in (0, 0.01]. Omitted or 0: the model's default (1e-13 for toroidal, 1e-12 for toroidal-newton). Part of the cache key."
          exclusiveMinimum: 0
          maximum: 0.01
        budget:
          type: number
          description: "Compute budget of this request, seconds, at most the daemon's --max-request-seconds (default 5), which is also the budget when this is absent or 0. Past it the computation stops: 422 over_budget, field budget. Not part of the cache key."
          exclusiveMinimum: 0
          maximum: 86400
        increments:
          type: integer
          description: "toroidal-newton: number of contact-angle continuation steps, 1 to 1000; omitted or 0: 8. Part of the cache key."
          minimum: 1
          maximum: 1000
        max_error:
          type: number
          description: "Model \"auto\": the largest relative error in F allowed, against the exact meniscus, in (0, 1]; auto answers with the cheapest model whose error bound for the case is within it (the reply's model names it). Omitted or 0: the toroidal model's bound for the case's region (GET /models). Part of the cache key."
          exclusiveMinimum: 0
          maximum: 1
        separation_min:
          type: number
          description: "First separation, m, in [0, 1e12]."
          default: 0
          minimum: 0
          maximum: 1000000000000.0
        separation_max:
          type: number
          description: "Last separation, m, > separation_min, at most 1e12. Omitted (or -1): the rupture distance of the criterion in use."
          exclusiveMinimum: 0
          maximum: 1000000000000.0
        points:
          type: integer
          default: 101
          description: Number of points, both ends included.
          minimum: 2
          maximum: 10001
        spacing:
          type: string
          enum:
            - linear
            - log
          default: linear
          description: "Point spacing. \"log\" with separation_min = 0 puts the first point at 0 and spaces the other points logarithmically from separation_max*1e-6."
        contact_angle_receding:
          type: number
          description: "Receding contact angle on both spheres, degrees, 0 <= theta < 180, used when motion is \"retract\" (hysteresis). Give this OR contact_angle_receding_a / _b."
          minimum: 0
          exclusiveMaximum: 180
        contact_angle_receding_a:
          type: number
          description: "Receding contact angle on sphere a, degrees, 0 <= theta < 180; used when motion is \"retract\" (hysteresis). Omitted or -1: the contact angle."
          minimum: 0
          exclusiveMaximum: 180
        contact_angle_receding_b:
          type: number
          description: "Receding contact angle on sphere b, degrees, 0 <= theta < 180; used when motion is \"retract\" (hysteresis). Omitted or -1: the contact angle."
          minimum: 0
          exclusiveMaximum: 180
        motion:
          type: string
          enum:
            - none
            - approach
            - retract
            - cycle
          default: none
          description: "How the pair moves (hysteresis): \"approach\" solves with the contact angles (advancing), \"retract\" with the receding ones; \"none\" (default): static, the contact angles. \"cycle\": both branches and the work of rupture (a CycleResponse: each branch is exactly the curve of that motion; needs a receding angle, else 400 invalid_input naming contact_angle_receding)."
        bridge:
          type: string
          enum:
            - at_contact
            - exists
          default: at_contact
          description: "Read by motion \"cycle\" only: \"at_contact\" (default), the approach's bridge forms when the spheres touch, so every approach point at a separation > 0 is not_formed with force 0; \"exists\": the bridge is there all along (e.g. left from an earlier retraction) and the approach is the whole curve of the contact angles."
      required:
        - radius_a
        - radius_b
        - volume
        - surface_tension
      oneOf:
        -
          required:
            - contact_angle
        -
          required:
            - contact_angle_a
            - contact_angle_b
    ForceResponse:
      type: object
      description: "One capillary force, SI units, in the caller's a/b labels."
      properties:
        force:
          type: number
          description: Capillary force, N, attractive positive (0 when ruptured).
        force_normalised:
          type: number
          description: "F* = F / (pi R_max sigma), eqs. 5-6 of the paper."
        force_tension:
          type: number
          description: Surface-tension part of eq. 3, N.
        force_pressure:
          type: number
          description: Pressure part of eq. 3, N (positive when the liquid is in suction).
        pressure_difference:
          type: number
          description: "Laplace pressure difference p_liquid - p_gas, Pa; negative means suction."
        ruptured:
          type: boolean
          description: true if the separation is beyond the rupture distance (no solve is run).
        status:
          type: string
          enum:
            - ok
            - ruptured
        rupture_distance:
          type: number
          description: Rupture distance of the criterion in use, m.
        rupture_criterion:
          type: string
          enum:
            - lian
            - model
            - willett
        filling_angle_a:
          type: number
          description: "Half-filling angle on the caller's sphere a, degrees."
        filling_angle_b:
          type: number
          description: "Half-filling angle on the caller's sphere b, degrees."
        neck_radius:
          type: number
          description: "Radius of the bridge's neck (gorge), m."
        meridian_radius:
          type: number
          description: Radius rho of the circular meridian, m.
        centre_x:
          type: number
          description: "Meridian circle centre along the axis from the centre of the caller's sphere a towards b, m."
        centre_y:
          type: number
          description: "Meridian circle centre's distance from the axis, m."
        model:
          type: string
        error_bound:
          type:
            - number
            - "null"
          description: "Relative error bound in F of the model that answered, for this case's region of the domain, measured against the exact meniscus (GET /models; lib/auto_bounds.c); null when none is established (a model without bounds, a non-default tolerance, a region without enough cases, or one where the model answers beyond the exact bridge's stability limit)."
        normalised:
          "$ref": "#/components/schemas/Normalised"
        solver:
          type: object
          properties:
            iterations:
              type: integer
              description: Solver iterations (all increments).
            residual:
              type: number
              description: Final relative residual (model-specific).
          required:
            - iterations
            - residual
        cached:
          type: boolean
          description: true if the normalised result came from the cache (the numbers are bit-identical to a fresh solve).
        force_viscous:
          type: number
          description: "Viscous force, N, attractive positive (only with the viscous effect; 0 for a ruptured bridge)."
        force_total:
          type: number
          description: "force + force_viscous, N (only with the viscous effect)."
        effects:
          type: array
          items:
            type: string
            enum:
              - capillary
              - wetting
              - hysteresis
              - viscous
              - rupture
          description: "The effects computed, in this order: capillary and rupture always, wetting when an angle in use is non-zero, hysteresis with motion approach/retract, viscous with viscosity > 0. Fields of effects not computed are absent."
      required:
        - force
        - force_normalised
        - force_tension
        - force_pressure
        - pressure_difference
        - ruptured
        - status
        - rupture_distance
        - rupture_criterion
        - filling_angle_a
        - filling_angle_b
        - neck_radius
        - meridian_radius
        - centre_x
        - centre_y
        - model
        - error_bound
        - normalised
        - solver
        - cached
    Normalised:
      type: object
      description: "The normalised inputs that were solved, in the paper's order: index a is the LARGER sphere (radius 1), lengths / R_max, volume / R_max^3, each rounded to 12 significant digits (the cache key; see the cache section of info.description)."
      properties:
        radius_ratio:
          type: number
          description: "r = R_min / R_max, in (0, 1]."
        separation:
          type: number
          description: "d* = separation / R_max."
        volume:
          type: number
          description: "V* = V / R_max^3."
        contact_angle_a:
          type: number
          description: Angle on the larger sphere, degrees.
        contact_angle_b:
          type: number
          description: Angle on the smaller sphere, degrees.
        swapped:
          type: boolean
          description: "true if the caller's b is the larger sphere (so the normalised a is the caller's b)."
      required:
        - radius_ratio
        - separation
        - volume
        - contact_angle_a
        - contact_angle_b
        - swapped
    CurveResponse:
      type: object
      properties:
        points:
          type: array
          items:
            "$ref": "#/components/schemas/CurvePoint"
        rupture_distance:
          type: number
          description: Rupture distance of the criterion in use, m.
        rupture_criterion:
          type: string
          enum:
            - lian
            - model
            - willett
        model:
          type: string
        normalised:
          type: object
          description: "The normalised case (as in /force, without separation) and d*_rup."
          properties:
            radius_ratio:
              type: number
              description: "r = R_min / R_max, in (0, 1]."
            volume:
              type: number
              description: "V* = V / R_max^3."
            contact_angle_a:
              type: number
              description: Angle on the larger sphere, degrees.
            contact_angle_b:
              type: number
              description: Angle on the smaller sphere, degrees.
            swapped:
              type: boolean
              description: "true if the caller's b is the larger sphere (so the normalised a is the caller's b)."
            rupture_distance:
              type: number
              description: "d*_rup = rupture_distance / R_max."
        cached:
          type: boolean
      required:
        - points
        - rupture_distance
        - rupture_criterion
        - model
        - normalised
        - cached
    CurvePoint:
      type: object
      properties:
        separation:
          type: number
          description: Separation, m.
        force:
          type:
            - number
            - "null"
          description: "Force, N (0 when ruptured; null when this point failed)."
        force_normalised:
          type:
            - number
            - "null"
          description: "F* (null when this point failed)."
        ruptured:
          type: boolean
        status:
          type: string
          enum:
            - ok
            - ruptured
            - no_bridge
            - not_converged
            - bad_function
            - not_supported
            - not_formed
          description: "A point the model cannot solve does not fail the request: it carries its error code and null forces. not_formed: a cycle's approach point before contact, where the bridge has not formed yet (force 0)."
        model:
          type:
            - string
            - "null"
          description: "Model \"auto\" only: the model chosen for this point, as /force chooses for that separation (\"auto\" where none is known to reach max_error; null for a not_formed point)."
        error_bound:
          type:
            - number
            - "null"
          description: "Model \"auto\" only: that model's relative error bound in F at this point (null where none is established)."
      required:
        - separation
        - force
        - force_normalised
        - ruptured
        - status
    CycleResponse:
      type: object
      description: "POST /curve with motion \"cycle\": the pair brought into contact and pulled apart again."
      properties:
        motion:
          type: string
          enum:
            - cycle
        bridge:
          type: string
          enum:
            - at_contact
            - exists
        approach:
          description: "The approach branch: the curve of motion approach (the contact angles, advancing) over the request's range, points in increasing separation (travelled from the last to the first); with bridge at_contact every point at a separation > 0 is not_formed. The object of a plain /curve reply (CurveResponse) without cached."
          type: object
        retract:
          description: "The retraction branch: exactly the curve of motion retract (the receding angles) over the request's range: the object of that plain /curve reply (CurveResponse) without cached."
          type: object
        work_of_rupture:
          type: number
          description: "Integral of F dd over the retraction from contact to its rupture distance, J: Simpson's rule on 1001 linear points of its own (independent of the range shown). Absent when it cannot be computed (then work_error says why)."
        work_error:
          description: "Why work_of_rupture is absent, e.g. a point of the retraction without a bridge before the criterion's rupture distance (the model's bridge breaks earlier: try rupture \"model\")."
          allOf:
            -
              "$ref": "#/components/schemas/Error/properties/error"
        effects:
          type: array
          items:
            type: string
            enum:
              - capillary
              - wetting
              - hysteresis
              - rupture
        cached:
          type: boolean
          description: "true if all three curves (the branches and the work's) came from the cache."
      required:
        - motion
        - bridge
        - approach
        - retract
        - effects
        - cached
    Health:
      type: object
      properties:
        status:
          const: ok
        version:
          type: string
          description: PENDULAR_VERSION.
        solver_version:
          type: integer
          description: PENDULAR_SOLVER_VERSION (part of every cache key).
        cache:
          type: boolean
          description: false when running without a cache (--no-cache, or a cache file that could not be used) or when results are no longer stored (the file was deleted or replaced).
        cache_problem:
          type:
            - string
            - "null"
          description: "null, or why the cache that was asked for is not in use: a file that is not a pendulard cache (left untouched), a damaged file (left alone), or a file deleted or replaced while running."
        models:
          type: array
          items:
            type: string
          description: The model names this build accepts.
      required:
        - status
        - version
        - solver_version
        - cache
        - models
    Error:
      type: object
      properties:
        error:
          type: object
          properties:
            code:
              type: string
              enum:
                - invalid_json
                - unknown_field
                - missing_field
                - wrong_type
                - invalid_input
                - not_found
                - method_not_allowed
                - unsupported_media_type
                - payload_too_large
                - no_bridge
                - not_converged
                - bad_function
                - not_supported
                - over_budget
                - shutting_down
                - busy
                - not_implemented
                - internal_error
              description: "Machine-readable code; see info.description for the table."
            message:
              type: string
              description: A complete sentence for people.
            field:
              type: string
              description: The request field at fault, when there is one.
          required:
            - code
            - message
      required:
        - error
    SceneParticle:
      type: object
      additionalProperties: false
      required:
        - id
        - position
        - radius
      properties:
        id:
          type: integer
          description: "The particle's name, unique in the scene; bridges and the response refer to it."
        position:
          type: array
          items:
            type: number
          minItems: 3
          maxItems: 3
          description: "Centre [x, y, z], m (finite)."
        radius:
          type: number
          description: "Radius, m, in [1e-12, 1e12]."
        contact_angle:
          type: number
          description: "Its contact angle (advancing), degrees, 0 <= theta < 180; omitted: the scene's contact_angle."
        contact_angle_receding:
          type: number
          description: "Its receding contact angle, degrees, used for separating pairs (hysteresis); omitted: the scene's."
        velocity:
          type: array
          items:
            type: number
          minItems: 3
          maxItems: 3
          description: "Velocity [vx, vy, vz], m/s; a particle without one, in a scene where some have one, is at rest. The relative normal velocity of a pair chooses its branch (approach/retract) and drives the viscous force."
    SceneBridgeIn:
      type: object
      additionalProperties: false
      required:
        - a
        - b
        - volume
      properties:
        a:
          type: integer
          description: id of one particle.
        b:
          type: integer
          description: id of the other.
        volume:
          type: number
          description: "Liquid volume, m^3."
    SceneRequest:
      type: object
      description: "A granular assembly. Either bridges (exactly those are solved; a ruptured one is reported as ruptured) or volume_per_bridge (every pair within the rupture distance of a bridge of that volume gets one, found on a uniform cell grid, O(N)). Overlapping particles are in contact and solved at separation 0. Unknown fields are rejected. The body has its own size limit (pendulard --scene-max-mib, default 64 MiB: 413 beyond) and a particle limit (--scene-max-particles, default 200000: 400 beyond)."
      additionalProperties: false
      required:
        - particles
        - surface_tension
      properties:
        particles:
          type: array
          items:
            "$ref": "#/components/schemas/SceneParticle"
        bridges:
          type: array
          minItems: 1
          items:
            "$ref": "#/components/schemas/SceneBridgeIn"
        volume_per_bridge:
          type: number
          description: "Liquid volume of every bridge, m^3, when no bridges are given. Any rupture criterion: the search reaches as far as the criterion's largest distance over the scene's pairs (closed forms for lian and willett; for model the model's limit between two of the smallest spheres at the largest angle), and each pair is decided by its own distance."
        surface_tension:
          type: number
          description: "N/m, in [1e-12, 1e12]."
        contact_angle:
          type: number
          default: 0
          description: "Default contact angle (advancing), degrees, 0 <= theta < 180."
        contact_angle_receding:
          type: number
          description: Default receding contact angle, degrees.
        motion:
          type: string
          enum:
            - none
            - approach
            - retract
          default: none
          description: The branch of every pair when the particles have no velocities.
        viscosity:
          type: number
          description: "Pa s; with particle velocities, adds the viscous force of each bridge (Pitois et al. 2000)."
        min_gap:
          type: number
          default: 0
          description: "Viscous gap floor, m; 0: R*/100 per pair."
        model:
          type: string
          default: toroidal
          description: "Physics model of every bridge; auto chooses per bridge (the cheapest model within max_error for that pair, as /force would) and each bridge names its choice."
        rupture:
          type: string
          default: lian
          description: Rupture criterion.
        tolerance:
          type: number
          description: "Relative tolerance of each solve; 0: the model's default."
        increments:
          type: integer
          description: toroidal-newton continuation steps.
        max_iterations:
          type: integer
          description: Iteration cap per solve.
        max_error:
          type: number
          description: "Model auto: the largest relative error in F allowed for each bridge, in (0, 1]; 0 or omitted: the toroidal model's bound for the bridge."
    SceneBridge:
      type: object
      required:
        - a
        - b
        - separation
        - contact
        - force
        - ruptured
      properties:
        a:
          type: integer
        b:
          type: integer
        separation:
          type: number
          description: "Surface gap, m (negative: overlap)."
        contact:
          type: boolean
          description: "Overlapping: solved at separation 0."
        force:
          type: array
          items:
            type: number
          minItems: 3
          maxItems: 3
          description: "Capillary force on particle a, N, along the centre line (towards b when attractive); -force acts on b."
        force_viscous:
          type: array
          items:
            type: number
          minItems: 3
          maxItems: 3
          description: Viscous force on a, N (only with the viscous effect).
        force_total:
          type: array
          items:
            type: number
          minItems: 3
          maxItems: 3
          description: "force + force_viscous (only with the viscous effect)."
        model:
          type: string
          description: "Model auto only: the model chosen for this bridge."
        error_bound:
          type:
            - number
            - "null"
          description: "Model auto only: that model's relative error bound in F for this bridge (null: none established)."
        ruptured:
          type: boolean
    SceneResponse:
      type: object
      required:
        - bridges
        - particles
        - counts
        - effects
        - model
        - rupture_criterion
        - time_seconds
      properties:
        bridges:
          type: array
          items:
            "$ref": "#/components/schemas/SceneBridge"
        particles:
          type: array
          items:
            type: object
            required:
              - id
              - force
            properties:
              id:
                type: integer
              force:
                type: array
                items:
                  type: number
                minItems: 3
                maxItems: 3
                description: "Net force, N: the sum of its bridges' (total) forces."
        counts:
          type: object
          required:
            - particles
            - pairs_examined
            - bridges
            - bridges_solved
            - cache_hits
          properties:
            particles:
              type: integer
            pairs_examined:
              type: integer
            bridges:
              type: integer
            bridges_solved:
              type: integer
            cache_hits:
              type: integer
        effects:
          type: array
          items:
            type: string
            enum:
              - capillary
              - wetting
              - hysteresis
              - viscous
              - rupture
        model:
          type: string
        rupture_criterion:
          type: string
        time_seconds:
          type: number
          description: Time spent on the request in the daemon, s.
    Models:
      type: object
      properties:
        models:
          type: array
          items:
            type: object
            properties:
              name:
                type: string
              domain:
                type: string
              auto_candidate:
                type: boolean
              figures:
                oneOf:
                  -
                    type: "null"
                  -
                    type: object
                    properties:
                      time_ns_median:
                        type: number
                      error_median:
                        type: number
                      error_max:
                        type: number
                        description: largest finite relative error seen
                      cases:
                        type: integer
                      regions_bounded:
                        type: integer
                    required:
                      - time_ns_median
                      - error_median
                      - error_max
                      - cases
                      - regions_bounded
            required:
              - name
              - domain
              - auto_candidate
              - figures
        auto:
          type: object
          properties:
            default_max_error:
              type: number
              description: "max_error where toroidal has no bound of its own: the toroidal model's largest bound"
            regions:
              type: integer
            provenance:
              type: string
          required:
            - default_max_error
            - regions
            - provenance
      required:
        - models
        - auto
  responses:
    Preflight:
      description: "A CORS preflight: no body; Allow and Access-Control-Allow-Methods list the path's methods (and OPTIONS), Access-Control-Allow-Headers the request headers a page may send. Access-Control-Allow-Origin only with pendulard --cors-origin."
      headers:
        Allow:
          description: "The path's methods."
          schema:
            type: string
        Access-Control-Allow-Methods:
          description: "The path's methods and OPTIONS."
          schema:
            type: string
        Access-Control-Allow-Headers:
          description: Content-Type, Accept, X-Request-Id.
          schema:
            type: string
        Access-Control-Max-Age:
          description: "600 seconds."
          schema:
            type: integer
        Access-Control-Allow-Origin:
          description: The --cors-origin value (absent without it).
          schema:
            type: string
    PreflightTooLarge:
      description: "A declared Content-Length over 16 MiB: payload_too_large, answered before reading the body."
      content:
        application/json:
          schema:
            "$ref": "#/components/schemas/Error"
  headers:
    X-Cache:
      description: hit or miss (absent when running without a cache).
      schema:
        type: string
        enum:
          - hit
          - miss
