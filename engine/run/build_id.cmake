# Writes OUT (build_id.hpp) with IMPACT_BUILD_ID: the project version and
# the source's git commit (with -dirty for uncommitted changes), rewritten
# only when it changes. A checkpoint records it and is resumed only by the
# same build (run/checkpoint.cpp). Run at every build (engine/run/CMakeLists.txt).
execute_process(COMMAND git -C "${SOURCE_DIR}" describe --always --dirty --abbrev=12
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE failed ERROR_QUIET)
if(failed OR commit STREQUAL "")
  set(commit "no git commit")
endif()
set(text "#pragma once\n#define IMPACT_BUILD_ID \"impact ${VERSION} (${commit})\"\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
else()
  set(old "")
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
