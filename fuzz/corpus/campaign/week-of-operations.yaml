# A week of operations (config/scenarios/week.yaml: the outdoor cycle for
# 7 days in weather that changes over the week), flown over 4 seeds: 4 weeks
# of independent weather and noise, the evidence a long-duration claim needs.
# Each week takes about 36 min of one core.
#   aerie campaign config/campaigns/week-of-operations.yaml --out DIR
name: week-of-operations
scenario: ../scenarios/week.yaml
seeds: 1:4
duration: 7d
