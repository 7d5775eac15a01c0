add_library(hdrl_hdc STATIC phasor_encoder.cpp stacked_ensemble.cpp kernel_dispatch.cpp
  kernels_isa.cpp)
target_link_libraries(hdrl_hdc PUBLIC hdrl_core Eigen3::Eigen PRIVATE fmt::fmt ${hdrl_own_code})

# The kernels (hdrl/hdc/kernels.hpp) as the library's own flags build them are the baseline path;
# a portable x86-64 build adds wider ones, chosen at run time (kernel_dispatch.cpp).
if(HDRL_NATIVE)
  set(hdrl_baseline_kernels native)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(hdrl_baseline_kernels sse2)
  set(hdrl_wider_kernels avx2 avx512)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
  set(hdrl_baseline_kernels neon)
else()
  set(hdrl_baseline_kernels generic)
endif()
target_compile_definitions(hdrl_hdc PRIVATE HDRL_BASELINE_KERNEL_PATH=${hdrl_baseline_kernels})

# Each wider path is kernels_isa.cpp compiled with its flags. Its Eigen (and standard library)
# template instances carry the same names as the baseline's, and the linker would keep one copy
# of each for the whole program, which could put AVX-512 code on the SSE2 path or the reverse.
# So each path is linked on its own first (ld -r, its COMDAT groups resolved inside it) and every
# symbol but its KernelPath is made local: no instance of it can stand in for another's. GCC
# would mark the statics of inline functions "unique" instead, which stay global.
set(hdrl_kernel_flags_avx2 -mavx2 -mfma)
set(hdrl_kernel_flags_avx512 -mavx2 -mfma -mavx512f -mavx512dq -mavx512bw -mavx512vl
    ${hdrl_avx512_header_warnings_off})
# GNU ld does the partial link whichever linker links the programs: lld lacks
# --force-group-allocation.
if(hdrl_wider_kernels)
  find_program(HDRL_GNU_LD NAMES ld.bfd REQUIRED)
endif()
foreach(path ${hdrl_wider_kernels})
  add_library(hdrl_kernels_${path} OBJECT kernels_isa.cpp)
  target_link_libraries(hdrl_kernels_${path} PRIVATE Eigen3::Eigen hdrl_warnings)
  target_include_directories(hdrl_kernels_${path} PRIVATE ${PROJECT_SOURCE_DIR}/include)
  # Position-independent whatever hdrl_hdc is: the Python module makes it so.
  set_target_properties(hdrl_kernels_${path} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_definitions(hdrl_kernels_${path} PRIVATE HDRL_KERNEL_PATH=${path}
                             HDRL_BASELINE_KERNEL_PATH=${hdrl_baseline_kernels})
  target_compile_options(hdrl_kernels_${path} PRIVATE ${hdrl_kernel_flags_${path}}
                         $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
  set(isolated ${CMAKE_CURRENT_BINARY_DIR}/kernels_${path}.o)
  add_custom_command(OUTPUT ${isolated}
    COMMAND ${HDRL_GNU_LD} -r --force-group-allocation -o ${isolated}
            $<TARGET_OBJECTS:hdrl_kernels_${path}>
    COMMAND ${CMAKE_OBJCOPY} --keep-global-symbol=hdrl_kernels_${path} ${isolated}
    DEPENDS hdrl_kernels_${path} $<TARGET_OBJECTS:hdrl_kernels_${path}>
    COMMENT "Isolating the ${path} kernels" VERBATIM COMMAND_EXPAND_LISTS)
  target_sources(hdrl_hdc PRIVATE ${isolated})
  string(TOUPPER ${path} upper)
  target_compile_definitions(hdrl_hdc PRIVATE HDRL_HAVE_KERNELS_${upper})
endforeach()
