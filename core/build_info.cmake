# Writes the build facts header at build time (not only at configure time), so that a result's
# commit is the commit that was built; "-dirty" marks uncommitted changes to tracked files.
# configure_file rewrites OUT only when its text changes.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${SOURCE_DIR}
  OUTPUT_VARIABLE WALKER_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT WALKER_GIT_COMMIT)
  set(WALKER_GIT_COMMIT "unknown")
else()
  execute_process(COMMAND git status --porcelain --untracked-files=no WORKING_DIRECTORY ${SOURCE_DIR}
    OUTPUT_VARIABLE WALKER_GIT_DIRTY OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(WALKER_GIT_DIRTY)
    string(APPEND WALKER_GIT_COMMIT "-dirty")
  endif()
endif()
configure_file(${IN} ${OUT} @ONLY)
