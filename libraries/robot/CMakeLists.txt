# The robot-design chain of seed 003: fin mechanisms, motor loads, control
find_package(NLopt REQUIRED)
swim_add_library(swimRobot)
target_link_libraries(swimRobot PUBLIC swimKinematics PRIVATE NLopt::nlopt)
