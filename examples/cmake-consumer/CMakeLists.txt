# A project that uses an installed quadtwist through its CMake package:
#   cmake -S examples/cmake-consumer -B build/consumer -DCMAKE_PREFIX_PATH=<install prefix>
#   cmake --build build/consumer && build/consumer/quadtwist_consumer [preset]
# scripts/test-install.sh does exactly this against a temporary prefix (CTest:
# install.cmake_consumer).
cmake_minimum_required(VERSION 3.25)
project(quadtwist_consumer LANGUAGES CXX)

find_package(quadtwist 0.1 REQUIRED)

add_executable(quadtwist_consumer main.cpp)
target_link_libraries(quadtwist_consumer PRIVATE quadtwist::quadtwist)
