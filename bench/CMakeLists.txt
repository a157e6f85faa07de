add_executable(acoga-bench acoga_bench.cpp)
target_link_libraries(acoga-bench PRIVATE acoga Threads::Threads)
# The commit a record was made with (bench/git_commit.cmake), refreshed at every build.
set(_acoga_commit_header "${CMAKE_CURRENT_BINARY_DIR}/generated/acoga_git_commit.h")
add_custom_target(acoga-bench-commit
                  COMMAND "${CMAKE_COMMAND}" "-DSRC=${PROJECT_SOURCE_DIR}" "-DOUT=${_acoga_commit_header}"
                          -P "${CMAKE_CURRENT_SOURCE_DIR}/git_commit.cmake"
                  BYPRODUCTS "${_acoga_commit_header}" VERBATIM)
add_dependencies(acoga-bench acoga-bench-commit)
target_include_directories(acoga-bench PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
# The plain A* that the large-maps tables price the planners against (bench/baselines/README.md).
add_executable(astar_ref baselines/astar_ref.cpp)
