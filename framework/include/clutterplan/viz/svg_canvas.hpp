#pragma once
// A small dependency-free SVG writer working in world coordinates (metres, y up). Later drawings
// (pushes, plans, benchmarks) add layers to the same canvas.
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/shape.hpp"

namespace clutterplan {

/// Presentation attributes of one element; an empty dash and an opacity of 1 are omitted.
struct SvgStyle {
  std::string fill = "none";       ///< SVG paint of the inside, or "none"
  std::string stroke = "#000000";  ///< SVG paint of the outline
  double strokeWidthPx = 1.0;      ///< outline width [px]
  double opacity = 1.0;            ///< of the whole element, 0–1
  std::string dash;  ///< e.g. "4 2"
};

/// An SVG document being drawn: shapes at world points [m] (y up), titles and legends at pixel
/// positions (y down); str() writes the document.
class CLUTTERPLAN_API SvgCanvas {
 public:
  /// A canvas showing the world rectangle [min, max], `pixelsPerMetre` on screen, with a margin.
  SvgCanvas(const Vec2& worldMin, const Vec2& worldMax, double pixelsPerMetre = 1000.0,
            double marginPx = 40.0);

  /// A closed polygon through world points.
  void polygon(const std::vector<Vec2>& points_W, const SvgStyle& style);
  /// A circle of `radius` [m] about a world point.
  void circle(const Vec2& centre_W, double radius, const SvgStyle& style);
  /// `shape` at pose X_WS: a circle for a disc, otherwise the polygon of its vertices.
  void shape(const Shape& shape, const Pose2& X_WS, const SvgStyle& style);
  /// A line segment between two world points.
  void line(const Vec2& a_W, const Vec2& b_W, const SvgStyle& style);
  /// An open line through world points.
  void polyline(const std::vector<Vec2>& points_W, const SvgStyle& style);
  /// An arrow from a to b with a head of `headPx` pixels.
  void arrow(const Vec2& a_W, const Vec2& b_W, const SvgStyle& style, double headPx = 8.0);
  /// Text anchored at a world point ("start", "middle" or "end"), size in pixels.
  void text(const Vec2& at_W, const std::string& content, double sizePx = 12.0,
            const std::string& anchor = "middle", const std::string& colour = "#000000");
  /// Text at a pixel position (for titles and legends).
  void textPx(double xPx, double yPx, const std::string& content, double sizePx = 12.0,
              const std::string& anchor = "start", const std::string& colour = "#000000");
  /// A scale bar of `length` metres at the bottom left, and the world frame's axes beside it
  /// (x red, y green: which way the world's axes point; scene poses are in that frame).
  void scaleBar(double length);
  /// One legend entry at a pixel position: a swatch drawn in `swatch` (a short line, or a small
  /// filled box when its fill is set) and `label` after it. Returns the entry's width [px].
  double legendEntry(double xPx, double yPx, const std::string& label, const SvgStyle& swatch,
                     const std::string& labelColour = "#000000");
  /// Opens a group (`<g>` element) with this id; what is drawn next goes into it until endGroup.
  void beginGroup(const std::string& id);
  /// Closes the group opened last.
  void endGroup();

  /// Document width [px]: the world rectangle's at the scale, plus a margin on each side.
  double widthPx() const { return widthPx_; }
  /// Document height [px], the same way.
  double heightPx() const { return heightPx_; }
  /// The complete SVG document.
  std::string str(const std::string& title = "") const;

 private:
  Vec2 toPx(const Vec2& p_W) const;
  std::string styleAttributes(const SvgStyle& style) const;

  Vec2 min_;
  Vec2 max_;
  double scale_;
  double margin_;
  double widthPx_;
  double heightPx_;
  std::vector<std::string> elements_;
};

/// Escapes &, <, >, " and ' for SVG text and attributes.
CLUTTERPLAN_API std::string escapeXml(const std::string& text);

}  // namespace clutterplan
