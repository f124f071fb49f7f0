# Writes the version header with the current commit at build time (not only at configure time),
# so that provenance records name the commit the binary was built from. Rewrites the file only
# when its content changes, so an unchanged commit triggers no rebuild.
execute_process(
  COMMAND git describe --always --dirty --tags
  WORKING_DIRECTORY ${SOURCE_DIR}
  OUTPUT_VARIABLE RINGTIRE_GIT_COMMIT
  OUTPUT_STRIP_TRAILING_WHITESPACE
  ERROR_QUIET)
if(NOT RINGTIRE_GIT_COMMIT)
  set(RINGTIRE_GIT_COMMIT "unknown")
endif()
configure_file(${INPUT} ${OUTPUT}.new @ONLY)
file(COPY_FILE ${OUTPUT}.new ${OUTPUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUTPUT}.new)
