# check_doc_example.cmake — the library_doc_example test: the first ```cpp block of DOC
# (docs/LIBRARY.md) must equal SOURCE (tests/install_consumer/main.cpp), byte for byte; where
# not, the block is written to OUT for a diff.
#   cmake -DDOC=... -DSOURCE=... -DOUT=... -P check_doc_example.cmake
file(READ ${DOC} doc)
file(READ ${SOURCE} source)
string(FIND "${doc}" "\n```cpp\n" begin)
if(begin EQUAL -1)
  message(FATAL_ERROR "${DOC} has no ```cpp block")
endif()
math(EXPR begin "${begin} + 8")
string(SUBSTRING "${doc}" ${begin} -1 rest)
string(FIND "${rest}" "\n```" end)
if(end EQUAL -1)
  message(FATAL_ERROR "${DOC}: the ```cpp block does not end")
endif()
math(EXPR end "${end} + 1")  # the block's last newline is the file's
string(SUBSTRING "${rest}" 0 ${end} block)
if(NOT block STREQUAL source)
  file(WRITE ${OUT} "${block}")
  message(FATAL_ERROR "${DOC}'s ```cpp block differs from ${SOURCE} (the block: ${OUT}; "
                      "diff them, then copy the file into the doc)")
endif()
