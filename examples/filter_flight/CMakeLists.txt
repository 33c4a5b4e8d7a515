# A program built against an installed adsbtrack (cmake --install build --prefix P):
#   cmake -S examples/filter_flight -B /tmp/ff -DCMAKE_PREFIX_PATH=P && cmake --build /tmp/ff
cmake_minimum_required(VERSION 3.22)
project(filter_flight LANGUAGES CXX)
find_package(adsbtrack 0.1 REQUIRED)
add_executable(filter_flight filter_flight.cc)
target_link_libraries(filter_flight PRIVATE adsbtrack::core)
