add_executable(acoga-bench acoga_bench.cpp)
target_link_libraries(acoga-bench PRIVATE acoga)
