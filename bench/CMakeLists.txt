add_executable(acoga-bench acoga_bench.cpp)
target_link_libraries(acoga-bench PRIVATE acoga Threads::Threads)
# The commit a record was made with, when the source is a git checkout.
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse --short=12 HEAD
                  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" OUTPUT_VARIABLE _acoga_commit
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
if(_acoga_commit)
  target_compile_definitions(acoga-bench PRIVATE ACOGA_GIT_COMMIT="${_acoga_commit}")
endif()
