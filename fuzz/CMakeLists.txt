# libFuzzer targets (-DILA_FUZZ=ON with clang++; the top-level CMakeLists instruments the
# library with -fsanitize=fuzzer-no-link,address,undefined). Run them with scripts/fuzz.sh;
# seed inputs are in fuzz/corpus/<target>/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ILA_FUZZ needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

function(ila_fuzz_target name source)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ila ila_flags nlohmann_json::nlohmann_json fmt::fmt)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(ILA_FUZZ_TARGETS ${ILA_FUZZ_TARGETS} ${name} PARENT_SCOPE)
endfunction()

set(formats msh vtk vtu obj off)
set(index 1)
foreach(f ${formats})
  ila_fuzz_target(fuzz_read_${f} fuzz_read_mesh.cpp)
  target_compile_definitions(fuzz_read_${f} PRIVATE ILA_FUZZ_FORMAT=${index})
  math(EXPR index "${index} + 1")
endforeach()
ila_fuzz_target(fuzz_polygon_json fuzz_polygon_json.cpp)
ila_fuzz_target(fuzz_fields_json fuzz_fields_json.cpp)
ila_fuzz_target(fuzz_mesh_quad fuzz_mesh_quad.cpp)
add_custom_target(fuzz DEPENDS ${ILA_FUZZ_TARGETS})
