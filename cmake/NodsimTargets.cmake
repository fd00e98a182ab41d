# Project-wide compile settings, applied per target so that third-party
# headers (included as SYSTEM) never trip -Werror.
# -Wno-restrict: GCC 12 reports false positives inside std::string operator+ (GCC bug 105329).
set(NODSIM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wno-restrict -Werror)

function(nodsim_target_settings target)
  target_compile_options(${target} PRIVATE ${NODSIM_WARNINGS})
  if(NODSIM_SANITIZE)
    # Eigen stops trusting malloc's 16-byte alignment under ASan and frees with
    # its own scheme, while the uninstrumented PCL libraries allocate Eigen
    # containers (point clouds) the plain way: clouds made inside PCL and freed
    # here would corrupt the heap. Keep the libraries' choice; ASan's malloc is
    # 16-byte aligned too.
    target_compile_definitions(${target} PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# Unity builds for a library's many small files that were split from one
# (one file per assertion kind; World by what it does): the files of a group
# are compiled as one, so the headers they share (Eigen, Bullet, yaml-cpp)
# are parsed once per group instead of once per file. Build time only: the
# code is the same, and NODSIM_UNITY=OFF builds file by file, as a check
# that each file includes what it uses.
option(NODSIM_UNITY "Compile groups of small files split from one as one" ON)
function(nodsim_unity target group)
  if(NODSIM_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
    set_source_files_properties(${ARGN} PROPERTIES UNITY_GROUP ${group})
  endif()
endfunction()

# nodsim_test(NAME lib SOURCES ... LIBS ...): one gtest binary, tests discovered into CTest.
function(nodsim_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  nodsim_target_settings(${name})
  if(NODSIM_UNITY)
    # One translation unit per test binary: each test file spends most of its
    # compile time parsing gtest, Eigen and the library headers it shares
    # with its neighbours.
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE BATCH UNITY_BUILD_BATCH_SIZE 0)
  endif()
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE NODSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES LABELS "${T_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()
