# The README's examples are these files, verbatim: cmake -DREADME=... -DEXAMPLES=<dir> -P check_readme.cmake
file(READ ${README} readme)
foreach(f example.c example.f90 example.py)
  file(READ ${EXAMPLES}/${f} text)
  string(FIND "${readme}" "${text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "README.md does not contain ${EXAMPLES}/${f} verbatim")
  endif()
endforeach()
