# The fault-injection suite (issue 19, docs/reliability.md): every file tres writes damaged in
# every way a disk, a copy or a hand can (truncated, a byte flipped, a digit changed, emptied,
# deleted) and every consumer run on it; and writes failed by a file-size limit, a file in place
# of a folder and, where the machine allows mounting, a full tmpfs. About 30 s in all.
set(fault_test_libs tres::common nlohmann_json::nlohmann_json)
if(TARGET tres::image)
  list(APPEND fault_test_libs tres::image)
endif()
tres_test_dir(faults LIBS ${fault_test_libs})
if(TARGET tres_test_faults AND TARGET tres::render)
  target_compile_definitions(tres_test_faults PRIVATE TRES_TEST_HAVE_RENDER=1)
endif()
