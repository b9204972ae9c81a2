# A tiny project outside hcut's tree that uses the installed engine: find_package(hcut CONFIG).
cmake_minimum_required(VERSION 3.22)
project(hcut_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(hcut 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hcut::hcut)
