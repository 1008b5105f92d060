# Writes version.hpp with the git revision of the working tree *now*: run at every build
# (target sphlab_version), so that the version a run directory records is the one that built the
# binary, not the one of the last CMake configure. The file is rewritten only when the revision
# changed, so an unchanged tree rebuilds nothing.
# Inputs: SOURCE_DIR, INPUT (version.hpp.in), OUTPUT, PROJECT_VERSION.
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE SPHLAB_GIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SPHLAB_GIT)
  set(SPHLAB_GIT "unknown")
endif()
configure_file(${INPUT} ${OUTPUT}.tmp @ONLY)
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUTPUT}.tmp)
