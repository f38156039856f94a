# Plain message structs shared between subsystems (header-only).
aerie_add_library(msgs DEPS aerie::core aerie::geometry opencv_core)
target_include_directories(aerie_msgs SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
