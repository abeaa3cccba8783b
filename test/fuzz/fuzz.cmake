# Fuzz targets (test/fuzz/fuzz_<target>.cpp): each is built with run_corpus.cpp into
# fuzz_<target> and run by ctest on its corpus and mutations of it (label unit: the sanitizer
# build runs them too). With AMS_FUZZ=ON and clang (scripts/fuzz) they are libFuzzer programs
# instead.
option(AMS_FUZZ "build the fuzz targets for libFuzzer (clang)" OFF)
set(AMS_FUZZ_MUTATIONS 20000 CACHE STRING "mutations of each corpus input in the fuzz ctests")
# ams_fuzz_target(NAME LIBRARY [MUTATIONS]): a target and the library it fuzzes.
function(ams_fuzz_target name lib)
  set(t fuzz_${name})
  set(mutations ${AMS_FUZZ_MUTATIONS})
  if(ARGC GREATER 2)
    set(mutations ${ARGV2})
  endif()
  set(sources ${PROJECT_SOURCE_DIR}/test/fuzz/${t}.cpp ${PROJECT_SOURCE_DIR}/test/fuzz/temp_input.cpp)
  if(AMS_FUZZ)
    add_executable(${t} ${sources})
    target_compile_options(${t} PRIVATE -fsanitize=fuzzer)
    target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${t} ${sources} ${PROJECT_SOURCE_DIR}/test/fuzz/run_corpus.cpp)
    add_test(NAME ${t} COMMAND ${t} --mutations ${mutations}
             ${PROJECT_SOURCE_DIR}/test/fuzz/corpus/${name})
    set_tests_properties(${t} PROPERTIES LABELS unit TIMEOUT 300)
  endif()
  target_link_libraries(${t} ${lib})
  target_compile_definitions(${t} PRIVATE AMS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME})
  add_dependencies(tests ${t})
endfunction()
ams_fuzz_target(nmea ams_guidance)
ams_fuzz_target(aog_frame ams_guidance)
ams_fuzz_target(isobus ams_guidance)
ams_fuzz_target(csv ams_io)
ams_fuzz_target(point_file ams_doe)
ams_fuzz_target(scenario ams_dem)
# A checkpoint load builds a small simulation each time (about 1 ms): fewer mutations.
ams_fuzz_target(checkpoint ams_dem 1500)
