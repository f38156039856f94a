base: scenarios/outdoor-4h.yaml
flights: 1
duration_h: 1
seeds: [3, 4]
fly_away_margin_m: 30
rows:
  - name: gps_outage
    why: seed
    fault: "{type: gps_outage, duration_s: 10}"
    at_s: 1
    expect: {takeoff: continue, mission: emergency_control, approach: continue,
             final_descent: continue, charging: continue}
  - name: gps_glitch
    why: seed
    fault: "{type: gps_glitch, duration_s: 5, offset_m: [3, 0, 0]}"
    at_s: 2
    expect: {takeoff: continue, mission: continue, approach: continue,
             final_descent: continue, charging: continue}
