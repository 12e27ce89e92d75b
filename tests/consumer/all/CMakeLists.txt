# A project outside rsec's tree that uses the whole installed library (the
# methods by name through rsec::sparsify), as
# another planner would: C++ only. .ci/run installs rsec, then configures,
# builds and runs this.
cmake_minimum_required(VERSION 3.25)
project(rsec_consumer_all LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(rsec 0.2 REQUIRED)
add_executable(sparsify_easy main.cpp)
target_link_libraries(sparsify_easy PRIVATE rsec::core rsec::parallel rsec::io rsec::sparsify)
