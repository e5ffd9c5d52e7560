# Writes OUT, a header defining SLUICE_BUILD as the checkout's `git describe` and DETAILS. It runs at every build,
# so that the solver's banner names the commit it was built from, and rewrites OUT only when the text changes, so
# that an unchanged commit recompiles nothing.
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY "${SOURCE}"
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT commit)
  set(commit "unknown")
endif()
set(text "#pragma once\n#define SLUICE_BUILD \"${commit} ${DETAILS}\"\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
