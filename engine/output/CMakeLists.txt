# output/: VTK frames and .pvd (VTK stays inside frame_writer.cpp), history, summary
# (nlohmann-json stays inside write_outputs.cpp).
add_library(impact_frames STATIC frame_writer.cpp)
target_include_directories(impact_frames PUBLIC ${IMPACT_ENGINE_DIR})
target_link_libraries(impact_frames PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML impact_warnings)
add_library(impact_output STATIC write_outputs.cpp output_folder.cpp checkpoint_file.cpp)
target_link_libraries(impact_output PUBLIC impact_model impact_frames
  PRIVATE nlohmann_json::nlohmann_json impact_warnings)
