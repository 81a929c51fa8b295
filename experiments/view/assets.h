#pragma once
/// \file The viewer's templates (experiments/view/assets/view.{html,css,js}), embedded by the build
/// (embed.cmake): NUL-terminated text.
namespace regrasp::view::assets {
extern const char* const html;  ///< the page, with the markers the page writer fills in
extern const char* const css;
extern const char* const js;
}  // namespace regrasp::view::assets
