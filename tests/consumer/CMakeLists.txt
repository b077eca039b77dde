# A minimal outside project: what an FES controller prototype does to use armfit.
cmake_minimum_required(VERSION 3.22)
project(armfit_consumer LANGUAGES CXX)
find_package(armfit CONFIG REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE armfit::engine)
add_executable(consumer_dynamics_only dynamics_only.cpp)
target_link_libraries(consumer_dynamics_only PRIVATE armfit::dynamics)
