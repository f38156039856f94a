# The paper's SITL landing study (Malyuta et al. 2019, §8.1): landings in a
# random 30 km/h wind whose direction walks. The paper flew 200 on the true
# vehicle pose and measured a 2-sigma error of 0.09 x 0.08 m; this campaign
# flies over 1000 in each of two cells: on the EKF and the rendered vision
# (the scenario's setup), and on the simulator's true state and pad pose
# (`navigation: truth`, the paper's footing). 5 landings in each of 205
# seeds (a run that ends in an emergency landing flies no more, hence the 5
# seeds beyond 200).
#   aerie campaign config/campaigns/paper-landing-study.yaml --out DIR
# A small version: add --seeds 1:4 --flights 1.
name: paper-landing-study
scenario: ../scenarios/landings-30kmh.yaml
seeds: 1:205
flights: 5
duration: 24h
sweep:
  navigation: [ekf, truth]
