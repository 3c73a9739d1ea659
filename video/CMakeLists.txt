# video: H.264 in MP4 through Debian's libavcodec, libavformat and libswscale (no GL: the frames
# come from the headless renderer as images).
add_library(kinelab_video STATIC video_writer.cpp)
target_include_directories(kinelab_video PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kinelab_video PUBLIC kinelab_scene PRIVATE PkgConfig::libav kinelab_warnings)
