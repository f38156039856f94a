# Plain message structs shared between subsystems (header-only).
aerie_add_library(msgs DEPS aerie::core aerie::geometry)
