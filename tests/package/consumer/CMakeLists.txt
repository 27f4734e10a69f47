# A project that uses an installed geoskel the way a user's would: find_package, one target.
cmake_minimum_required(VERSION 3.20)
project(geoskel_consumer LANGUAGES CXX)

find_package(geoskel 0.1 REQUIRED)

add_executable(consumer_static main.cpp)
target_link_libraries(consumer_static PRIVATE geoskel::geoskel)
add_executable(consumer_shared main.cpp)
target_link_libraries(consumer_shared PRIVATE geoskel::geoskel_shared)
