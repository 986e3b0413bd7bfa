# Fuzz targets (fuzz/): one per decoder of outside data, each a LLVMFuzzerTestOneInput.
#
# With LVDOT_FUZZ and clang they link libFuzzer (with ASan and UBSan, and the libraries are
# instrumented for coverage); otherwise, whenever the tests are built, the same sources
# link fuzz/replay_main.cpp, a driver that runs given files once. Either way ctest's
# fuzz_replay_<target> runs the committed seeds (fuzz/corpus/<target>) and every input that
# ever crashed (tests/fuzz_regressions/<target>) through the target.
set(LVDOT_FUZZ_TARGETS bag mcap db3 cdr pointcloud2 image compressed_image camera_info odometry tf
                       config_yaml det2d det3d truth livox)
set(LVDOT_LIBFUZZER OFF)
if(LVDOT_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(LVDOT_LIBFUZZER ON)
  # Coverage feedback from the code under test, not only from the targets.
  target_compile_options(lvdot_options INTERFACE -fsanitize=fuzzer-no-link)
elseif(LVDOT_FUZZ)
  message(STATUS "LVDOT_FUZZ: ${CMAKE_CXX_COMPILER_ID} has no libFuzzer; replay drivers only")
endif()

if(LVDOT_LIBFUZZER OR LVDOT_BUILD_TESTS)
  if(NOT LVDOT_LIBFUZZER)
    add_library(lvdot_fuzz_replay OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/replay_main.cpp)
    target_link_libraries(lvdot_fuzz_replay PRIVATE lvdot_options)
  endif()
  foreach(target ${LVDOT_FUZZ_TARGETS})
    add_executable(lvdot_fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_${target}.cpp)
    # The message targets use the bag layer's private parts (decode, the CDR reader).
    target_include_directories(lvdot_fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/ros/src)
    target_link_libraries(lvdot_fuzz_${target} PRIVATE lvdot_ros lvdot lvdot_media_codecs
                                                        lvdot_options)
    if(LVDOT_LIBFUZZER)
      target_compile_options(lvdot_fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
      target_link_options(lvdot_fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
      set(replay_args -runs=0)
    else()
      target_link_libraries(lvdot_fuzz_${target} PRIVATE lvdot_fuzz_replay)
      set(replay_args)
    endif()
    set(dirs)
    foreach(dir fuzz/corpus/${target} tests/fuzz_regressions/${target})
      if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
        list(APPEND dirs ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
      endif()
    endforeach()
    if(LVDOT_BUILD_TESTS AND dirs)
      add_test(NAME fuzz_replay_${target} COMMAND lvdot_fuzz_${target} ${replay_args} ${dirs})
    endif()
  endforeach()
  add_executable(lvdot_fuzz_seed_messages ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seed_messages.cpp)
  target_include_directories(lvdot_fuzz_seed_messages PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/ros/src)
  target_link_libraries(lvdot_fuzz_seed_messages PRIVATE lvdot_ros lvdot lvdot_media_codecs
                                                         lvdot_options)
endif()

# A few seeded corruptions of each input run through `lvdot` (scripts/corrupt-inputs; CI's
# scripts/fuzz runs the full 120 per bag under the sanitizers).
find_program(LVDOT_PYTHON3 python3)
if(LVDOT_BUILD_TESTS AND LVDOT_PYTHON3)
  add_test(NAME corrupt_inputs COMMAND ${LVDOT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/corrupt-inputs
                                       $<TARGET_FILE:lvdot_cli> --count 12 --jobs 2)
endif()
