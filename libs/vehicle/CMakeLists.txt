# The vehicle boundary (header-only): what the onboard software sees of a
# vehicle, whoever provides it (docs/architecture.md).
aerie_add_library(vehicle DEPS aerie::msgs aerie::core)
