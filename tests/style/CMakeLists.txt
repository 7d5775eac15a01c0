# Every C++ file of the project in its clang-format style (.clang-format at the root), so that a
# change of behaviour never arrives mixed with a reformatting. A file out of style fails with
# clang-format's own message, which names the file and the line. Pinned to Debian 12's
# clang-format 14: another version formats some constructs differently.
find_program(HDRL_CLANG_FORMAT clang-format-14)
if(NOT HDRL_CLANG_FORMAT)
  message(STATUS "clang-format-14 not found: the style test is not built (scripts/setup-debian.sh installs it)")
  return()
endif()
set(hdrl_style_patterns)
foreach(folder src include tests bench examples fuzz python)
  foreach(extension cpp hpp)
    list(APPEND hdrl_style_patterns "${PROJECT_SOURCE_DIR}/${folder}/*.${extension}")
  endforeach()
endforeach()
file(GLOB_RECURSE hdrl_style_sources CONFIGURE_DEPENDS ${hdrl_style_patterns})
add_test(NAME Style.EveryCppFileFollowsTheProjectsClangFormatStyle
  COMMAND ${HDRL_CLANG_FORMAT} --dry-run --Werror ${hdrl_style_sources})
