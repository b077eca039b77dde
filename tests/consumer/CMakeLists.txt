# A minimal outside project: what an FES controller prototype does to use armfit's engine.
cmake_minimum_required(VERSION 3.22)
project(armfit_consumer LANGUAGES CXX)
find_package(armfit 0.1 CONFIG REQUIRED COMPONENTS engine)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE armfit::engine)
