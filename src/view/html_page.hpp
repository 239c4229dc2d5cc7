// The viewer page of `extract --html` (html_page.cpp): HTML, CSS and the WebGL viewer in one
// string; html_writer.cpp puts the BRep's data blocks where kDataMark stands.
#pragma once

#include <string_view>

namespace meshbrep::view {

inline constexpr std::string_view kDataMark = "<!--MESHBREP-DATA-->";
extern const std::string_view kViewerPage;

}  // namespace meshbrep::view
