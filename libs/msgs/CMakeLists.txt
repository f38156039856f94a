# Plain message structs shared between subsystems (header-only). No OpenCV:
# images are plain pixel arrays (camera_frame.hpp), and the vision converts.
aerie_add_library(msgs DEPS aerie::core aerie::geometry)
