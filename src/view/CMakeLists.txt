# Pictures of the BRep: the palette, the software rasterizer, the PNG encoder, the HTML viewer.
target_sources(meshbrep PRIVATE
  palette.cpp
  raster.cpp
  png_writer.cpp
  html_page.cpp
  html_page.hpp
  html_writer.cpp
)
