#include "clutterplan/viz/svg_canvas.hpp"

#include <fmt/format.h>

#include <cmath>

namespace clutterplan {

std::string escapeXml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

SvgCanvas::SvgCanvas(const Vec2& worldMin, const Vec2& worldMax, double pixelsPerMetre,
                     double marginPx)
    : min_(worldMin), max_(worldMax), scale_(pixelsPerMetre), margin_(marginPx) {
  widthPx_ = (max_.x() - min_.x()) * scale_ + 2.0 * margin_;
  heightPx_ = (max_.y() - min_.y()) * scale_ + 2.0 * margin_;
}

Vec2 SvgCanvas::toPx(const Vec2& p) const {
  return {margin_ + (p.x() - min_.x()) * scale_, margin_ + (max_.y() - p.y()) * scale_};
}

std::string SvgCanvas::styleAttributes(const SvgStyle& s) const {
  std::string out = fmt::format(R"(fill="{}" stroke="{}" stroke-width="{:.2f}")", s.fill, s.stroke,
                                s.strokeWidthPx);
  if (s.opacity < 1.0) out += fmt::format(R"( opacity="{:.3f}")", s.opacity);
  if (!s.dash.empty()) out += fmt::format(R"( stroke-dasharray="{}")", s.dash);
  return out;
}

void SvgCanvas::polygon(const std::vector<Vec2>& points, const SvgStyle& style) {
  std::string list;
  for (const auto& p : points) {
    const Vec2 q = toPx(p);
    list += fmt::format("{:.2f},{:.2f} ", q.x(), q.y());
  }
  if (!list.empty()) list.pop_back();
  elements_.push_back(fmt::format(R"(<polygon points="{}" {}/>)", list, styleAttributes(style)));
}

void SvgCanvas::circle(const Vec2& centre, double radius, const SvgStyle& style) {
  const Vec2 c = toPx(centre);
  elements_.push_back(fmt::format(R"(<circle cx="{:.2f}" cy="{:.2f}" r="{:.2f}" {}/>)", c.x(),
                                  c.y(), radius * scale_, styleAttributes(style)));
}

void SvgCanvas::shape(const Shape& s, const Pose2& X_WS, const SvgStyle& style) {
  if (const auto* c = s.asCircle()) {
    circle(X_WS.translation(), c->radius(), style);
    return;
  }
  std::vector<Vec2> points;
  for (const auto& p : s.vertices()) points.push_back(X_WS * p);
  polygon(points, style);
}

void SvgCanvas::line(const Vec2& a, const Vec2& b, const SvgStyle& style) {
  const Vec2 p = toPx(a);
  const Vec2 q = toPx(b);
  elements_.push_back(fmt::format(R"(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}" {}/>)",
                                  p.x(), p.y(), q.x(), q.y(), styleAttributes(style)));
}

void SvgCanvas::polyline(const std::vector<Vec2>& points, const SvgStyle& style) {
  std::string list;
  for (const auto& p : points) {
    const Vec2 q = toPx(p);
    list += fmt::format("{:.2f},{:.2f} ", q.x(), q.y());
  }
  if (!list.empty()) list.pop_back();
  elements_.push_back(fmt::format(R"(<polyline points="{}" {}/>)", list, styleAttributes(style)));
}

void SvgCanvas::arrow(const Vec2& a, const Vec2& b, const SvgStyle& style, double headPx) {
  line(a, b, style);
  const Vec2 d = b - a;
  if (d.norm() == 0.0) return;
  const Vec2 u = d / d.norm();
  const double head = headPx / scale_;
  const Vec2 left = b - head * u + 0.5 * head * perp(u);
  const Vec2 right = b - head * u - 0.5 * head * perp(u);
  SvgStyle headStyle = style;
  headStyle.fill = style.stroke;
  headStyle.dash.clear();
  polygon({b, left, right}, headStyle);
}

void SvgCanvas::text(const Vec2& at, const std::string& content, double sizePx,
                     const std::string& anchor, const std::string& colour) {
  const Vec2 p = toPx(at);
  textPx(p.x(), p.y(), content, sizePx, anchor, colour);
}

void SvgCanvas::textPx(double xPx, double yPx, const std::string& content, double sizePx,
                       const std::string& anchor, const std::string& colour) {
  elements_.push_back(fmt::format(
      R"(<text x="{:.2f}" y="{:.2f}" font-family="sans-serif" font-size="{:.1f}" text-anchor="{}" fill="{}">{}</text>)",
      xPx, yPx, sizePx, anchor, colour, escapeXml(content)));
}

void SvgCanvas::scaleBar(double length) {
  const double x0 = margin_;
  const double y0 = heightPx_ - 12.0;
  const double x1 = x0 + length * scale_;
  elements_.push_back(fmt::format(
      R"(<path d="M {:.2f} {:.2f} v -6 M {:.2f} {:.2f} H {:.2f} v -6" fill="none" stroke="#000000" stroke-width="1.5"/>)",
      x0, y0, x0, y0, x1));
  textPx(0.5 * (x0 + x1), y0 - 9.0, fmt::format("{:g} cm", length * 100.0), 11.0, "middle");
  // The world frame's axes, right of the bar (screen y grows downwards, world y upwards).
  const double ax = x1 + 30.0;
  const double ay = y0 - 2.0;
  constexpr double kAxisPx = 26.0;
  elements_.push_back(fmt::format(
      R"(<g id="world_axes"><path d="M {0:.2f} {1:.2f} H {2:.2f} M {2:.2f} {1:.2f} l -6 -3 v 6 z" fill="#c62828" stroke="#c62828" stroke-width="1.5"/>)"
      R"(<path d="M {0:.2f} {1:.2f} V {3:.2f} M {0:.2f} {3:.2f} l -3 6 h 6 z" fill="#2e7d32" stroke="#2e7d32" stroke-width="1.5"/></g>)",
      ax, ay, ax + kAxisPx, ay - kAxisPx));
  textPx(ax + kAxisPx + 4.0, ay + 4.0, "x", 11.0, "start", "#c62828");
  textPx(ax, ay - kAxisPx - 4.0, "y", 11.0, "middle", "#2e7d32");
  textPx(ax + kAxisPx + 14.0, ay + 4.0, "world frame", 10.0, "start", "#424242");
}

double SvgCanvas::legendEntry(double xPx, double yPx, const std::string& label,
                              const SvgStyle& swatch, const std::string& labelColour) {
  constexpr double kSwatchPx = 18.0;
  if (swatch.fill != "none" && !swatch.fill.empty()) {
    elements_.push_back(fmt::format(R"(<rect x="{:.2f}" y="{:.2f}" width="{:.1f}" height="9" {}/>)",
                                    xPx, yPx - 8.0, kSwatchPx, styleAttributes(swatch)));
  } else {
    elements_.push_back(fmt::format(R"(<path d="M {:.2f} {:.2f} h {:.1f}" {}/>)", xPx, yPx - 3.5,
                                    kSwatchPx, styleAttributes(swatch)));
  }
  textPx(xPx + kSwatchPx + 4.0, yPx, label, 10.0, "start", labelColour);
  // Roughly 5.6 px per character at 10 px sans-serif, and a gap.
  return kSwatchPx + 4.0 + 5.6 * static_cast<double>(label.size()) + 14.0;
}

void SvgCanvas::beginGroup(const std::string& id) {
  elements_.push_back(fmt::format(R"(<g id="{}">)", escapeXml(id)));
}

void SvgCanvas::endGroup() { elements_.emplace_back("</g>"); }

std::string SvgCanvas::str(const std::string& title) const {
  std::string out = fmt::format(
      R"(<?xml version="1.0" encoding="UTF-8"?>)"
      "\n"
      R"(<svg xmlns="http://www.w3.org/2000/svg" width="{:.0f}" height="{:.0f}" viewBox="0 0 {:.0f} {:.0f}">)"
      "\n",
      widthPx_, heightPx_, widthPx_, heightPx_);
  if (!title.empty()) out += fmt::format("<title>{}</title>\n", escapeXml(title));
  out += fmt::format(R"(<rect x="0" y="0" width="{:.0f}" height="{:.0f}" fill="#ffffff"/>)",
                     widthPx_, heightPx_);
  out += "\n";
  for (const auto& element : elements_) out += element + "\n";
  out += "</svg>\n";
  return out;
}

}  // namespace clutterplan
