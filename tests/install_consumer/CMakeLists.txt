# A project outside the hatp tree that uses an installed hatp the way an embedder would:
# find_package(hatp) and hatp::hatp, nothing else. cmake/install_test.cmake builds and runs it.
cmake_minimum_required(VERSION 3.20)
project(hatp_consumer LANGUAGES CXX)

find_package(hatp 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hatp::hatp)
