# The flight bundle against the improved layout (docs/bundle-study/) in the
# 30 km/h landing study: 40 seeds of 5 landings with each bundle.
#   aerie campaign config/campaigns/bundle-comparison.yaml --out DIR
name: bundle-comparison
scenario: ../scenarios/landings-30kmh.yaml
seeds: 1:40
flights: 5
duration: 24h
sweep:
  bundle: [../bundles/flight.yaml, ../bundles/improved.yaml]
