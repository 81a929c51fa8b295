# regrasp::canvas: the drawing surface (cairo) under every picture. Below both sim (replay frames)
# and experiments/viz (map and plan pictures), so that neither reaches into the other.
add_library(regrasp_canvas canvas.cpp)
add_library(regrasp::canvas ALIAS regrasp_canvas)
target_link_libraries(regrasp_canvas PUBLIC regrasp::core PkgConfig::CAIRO PRIVATE $<BUILD_INTERFACE:regrasp::warnings>)
