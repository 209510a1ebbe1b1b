# Builds the C example with nothing but cc and pkg-config against the installed prefix, and runs it.
# cmake -DPREFIX=... -DCC=... -DEXAMPLE=example.c -DEOS=... -DOUT=<exe> -P pkgconfig_consumer.cmake
set(ENV{PKG_CONFIG_PATH} ${PREFIX}/lib/pkgconfig)
execute_process(COMMAND pkg-config --cflags --libs annsph OUTPUT_VARIABLE flags RESULT_VARIABLE rc
                OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pkg-config annsph failed")
endif()
separate_arguments(flags UNIX_COMMAND "${flags}")
execute_process(COMMAND ${CC} ${EXAMPLE} ${flags} -Wl,-rpath,${PREFIX}/lib -o ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cc ${EXAMPLE} with pkg-config's flags failed")
endif()
execute_process(COMMAND ${OUT} ${EOS} RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "E\\(8900, 300 K\\)")
  message(FATAL_ERROR "example built with pkg-config: exit ${rc}, output ${out}")
endif()
