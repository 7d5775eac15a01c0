# A project of its own that uses an installed hdrl, as any other project would:
#   cmake -S examples/downstream -B build/downstream -DCMAKE_PREFIX_PATH=<hdrl's install prefix>
#   cmake --build build/downstream && build/downstream/corridor
cmake_minimum_required(VERSION 3.25)
project(hdrl_downstream LANGUAGES CXX)

find_package(hdrl REQUIRED)

add_executable(corridor corridor.cpp)
target_link_libraries(corridor PRIVATE hdrl::hdrl)
