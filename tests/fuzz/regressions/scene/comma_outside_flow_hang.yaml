# 1D shock in copper with the Mie-Gruneise! EOS (issue 4): a 50 mm copper
# columsurfauniaxial strain (every node held in x and y: rollers on the side
# faces) hits a rigid frictionless wall at 500 m/s. By symmetry this is the
# symmetric plate impact of copper on copper at 1000 m/s (the wall is the
# mid-plane), so the particle velocity jump is up = 500 m/s and the shock
# runs into the bar at the Rankine-Hugoniot speed of copper's Us-up/ Us = 10.67 us, which then flies off at ~ +500 m/s.
# Copper: Steinberg 1996 (UCRL-MA-106439): rho0 8930, c0 3940 m/s,
# s 1.49 (1.489), gamma0 2.0 (2.02), Y0 120 MPa; E and nu of REFERENCES.md.
# demos/shock/shock_speed.py OUT reads Us and the wall stress from
# OUT/history.csv. tests/verification/test_: box, size: [2.5e-5, 2.5e-5, 0.05], cells: [1, 1, 2000], origin: [0, 0, 1.0e-7]}
    element: hex8
  , cells: [8, 80], or viscous, coefficientce}
