# Landing accuracy against the mean wind: calm to 45 km/h (12.5 m/s, the
# launch limit quoted for current commercial docks), 20 seeds of 5 landings
# in each. The same seeds fly every wind, so the cells are paired.
#   aerie campaign config/campaigns/wind-sweep.yaml --out DIR
name: wind-sweep
scenario: ../scenarios/landings-30kmh.yaml
seeds: 1:20
flights: 5
duration: 24h
sweep:
  wind.mean_kmh: [0, 15, 30, 45]
