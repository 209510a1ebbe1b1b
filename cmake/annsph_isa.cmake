# Per-ISA kernels: annsph_isa_kernels(TARGET SOURCES ... [INCLUDES ...] LINK ... [PIC]) adds SOURCES to TARGET.
# With ANNSPH_ISA_DISPATCH (the default unless ANNSPH_NATIVE) each source is compiled once per
# x86-64 level (baseline, v2, v3, v4: GCC's -march=x86-64-vN), each level's objects become one
# object with its own symbol names (cmake/annsph_isa_objects.cmake), and a generated file
# defines the public names as trampolines into the level chosen at start-up
# (annsph/common/isa.hpp: the best the CPU supports, or ANNSPH_ISA). Without dispatch the
# sources are compiled once, with the project's flags, as any other source.
#
# What a kernel source must respect (the script refuses the first three):
#  - no global data (one copy per level would diverge) and no target_clones;
#  - a class with virtual entry points has its key function (first non-inline virtual) outside
#    the kernel sources, so its vtable holds the dispatching names;
#  - its global functions are the entry points: their arguments must not depend on the ISA
#    (no simd vectors or fixed-size Eigen objects by value); Eigen's alignment is held at 16
#    bytes and its allocator at plain malloc at every level (as in the rest of the program), so a
#    matrix allocated at one level is valid, and freed correctly, at another.
# INCLUDES: TARGET's own include directories. LINK: the targets whose usage requirements (include paths, definitions) the sources need.
# FMA contraction is the project's (-ffp-contract=fast): v3 and v4 fuse multiply-adds and the
# baseline and v2 cannot, so results agree across levels to rounding, not bit for bit.
set(ANNSPH_ISA_LEVELS baseline v2 v3 v4)
# The levels above baseline are tuned for a current core: with GCC 12's generic tuning the
# net's layer loop (eos/src/ann_block_kernels.hpp) vectorises with lane shuffles and runs at the
# baseline's speed (bench/results/portable_build.md). The baseline level is the plain default.
set(ANNSPH_ISA_TUNE znver3 CACHE STRING "-mtune for the x86-64-v2/v3/v4 copies of the kernels")
set(_annsph_isa_flags_baseline "")
set(_annsph_isa_flags_v2 -march=x86-64-v2 -mtune=${ANNSPH_ISA_TUNE})
set(_annsph_isa_flags_v3 -march=x86-64-v3 -mtune=${ANNSPH_ISA_TUNE})
# GCC 12 warns inside its own AVX-512 intrinsics headers (their _mm512_undefined_pd is `__Y = __Y`) when Eigen or
# std::experimental::simd use them: false positives. The other levels' copies of the same sources keep the warnings.
set(_annsph_isa_flags_v4 -march=x86-64-v4 -mtune=${ANNSPH_ISA_TUNE} -Wno-maybe-uninitialized -Wno-uninitialized)
set(_annsph_isa_script ${CMAKE_CURRENT_LIST_DIR}/annsph_isa_objects.cmake)

function(annsph_isa_kernels target)
  cmake_parse_arguments(K "PIC" "" "SOURCES;INCLUDES;LINK" ${ARGN})
  if(NOT ANNSPH_ISA_DISPATCH)
    target_sources(${target} PRIVATE ${K_SOURCES})
    return()
  endif()
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/isa)
  set(dispatch_c ${dir}/${target}_dispatch.c)
  set(outputs)
  list(JOIN ANNSPH_ISA_LEVELS "|" levels)
  set(index 0)
  foreach(level IN LISTS ANNSPH_ISA_LEVELS)
    set(lib ${target}_isa_${level})
    add_library(${lib} OBJECT ${K_SOURCES})
    target_link_libraries(${lib} PRIVATE ${K_LINK})
    target_include_directories(${lib} PRIVATE ${K_INCLUDES})
    target_compile_options(${lib} PRIVATE ${_annsph_isa_flags_${level}})
    target_compile_definitions(${lib} PRIVATE ANNSPH_ISA_LEVEL=${index} EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MALLOC_ALREADY_ALIGNED=1)
    if(K_PIC)
      set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    endif()
    set(out ${dir}/${target}_${level}.o)
    set(extra_out)
    set(extra_arg)
    if(level STREQUAL "baseline")
      set(extra_out ${dispatch_c})
      set(extra_arg -DDISPATCH_C=${dispatch_c})
    endif()
    add_custom_command(OUTPUT ${out} ${extra_out}
      COMMAND ${CMAKE_COMMAND} "-DOBJECTS=$<JOIN:$<TARGET_OBJECTS:${lib}>,|>" -DOUT=${out} -DLIB=${target}
              -DLEVEL=${level} "-DLEVELS=${levels}" -DLD=${CMAKE_LINKER} -DNM=${CMAKE_NM}
              -DOBJCOPY=${CMAKE_OBJCOPY} -DOBJDUMP=${CMAKE_OBJDUMP} -DREADELF=${CMAKE_READELF} ${extra_arg} -P ${_annsph_isa_script}
      DEPENDS ${lib} $<TARGET_OBJECTS:${lib}> ${_annsph_isa_script}
      COMMENT "ISA ${level} kernels of ${target}" VERBATIM)
    list(APPEND outputs ${out})
    math(EXPR index "${index} + 1")
  endforeach()
  set_source_files_properties(${outputs} PROPERTIES EXTERNAL_OBJECT ON GENERATED ON)
  target_sources(${target} PRIVATE ${outputs} ${dispatch_c})
  set_property(TARGET ${target} PROPERTY ANNSPH_ISA_OBJECTS ${outputs})
endfunction()
