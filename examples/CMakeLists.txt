# armfit's examples: small programs an FES controller prototype starts from. This is an
# outside project: it builds against an installed armfit (find_package), as a user's would.
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<armfit's install prefix>
cmake_minimum_required(VERSION 3.22)
project(armfit_examples LANGUAGES CXX)
find_package(armfit 0.1 CONFIG REQUIRED COMPONENTS dynamics engine)

# Free fall of a fitted subject: the three experiments simulated from a parameters file.
add_executable(free_fall free_fall.cpp)
target_link_libraries(free_fall PRIVATE armfit::engine)

# Closed-loop tracking of a minimum-jerk movement with stimulation: PID + inverse-model
# feedforward at 1 kHz (tracking_controller.hpp), CSV and figure.
add_executable(track_minimum_jerk track_minimum_jerk.cpp)
target_link_libraries(track_minimum_jerk PRIVATE armfit::engine)

# The same controller, designed without the diagnosed terms, on a plant with them.
add_executable(robust_to_diagnosed_terms robust_to_diagnosed_terms.cpp)
target_link_libraries(robust_to_diagnosed_terms PRIVATE armfit::engine)
