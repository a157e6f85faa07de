# Writes OUT, a header defining ACOGA_GIT_COMMIT as the checkout's commit (with "-dirty" when cpp/
# or bench/, its results aside, differ from it), or "unknown" outside a git checkout. It runs at every
# build, not at configure time, so records never carry the commit of an older build tree; the
# file is rewritten only when its text changes, so an unchanged commit recompiles nothing.
set(_commit "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse --short=12 HEAD WORKING_DIRECTORY "${SRC}"
                  OUTPUT_VARIABLE _head OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _rc)
  if(_rc EQUAL 0 AND _head)
    set(_commit "${_head}")
    execute_process(COMMAND "${GIT_EXECUTABLE}" status --porcelain --untracked-files=no -- cpp bench
                            ":!bench/results" ":!bench/study"
                    WORKING_DIRECTORY "${SRC}" OUTPUT_VARIABLE _dirty ERROR_QUIET)
    if(_dirty)
      set(_commit "${_commit}-dirty")
    endif()
  endif()
endif()
set(_text "#define ACOGA_GIT_COMMIT \"${_commit}\"\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" _old)
endif()
if(NOT _old STREQUAL _text)
  file(WRITE "${OUT}" "${_text}")
endif()
