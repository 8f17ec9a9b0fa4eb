#pragma once
/// Colours and small painting helpers shared by the plant drawings, so that every plant looks
/// like part of one application. The palette is Okabe and Ito's, readable with every common
/// form of colour blindness and in print.

#include <QColor>
#include <QPainter>
#include <QPointF>
#include <QRectF>
#include <QRgb>
#include <QString>

namespace bps::widgets::drawing_style {

constexpr QRgb kBackground = 0xfffbfbfd;   ///< the canvas behind every drawing
constexpr QRgb kStructure = 0xff4d5360;    ///< rails, bases, fixed parts (dark slate)
constexpr QRgb kBody = 0xff0072b2;         ///< a moving body: the cart, the proximal links (blue)
constexpr QRgb kLink = 0xffe69f00;         ///< a pendulum or distal link (orange)
constexpr QRgb kAction = 0xff009e73;       ///< an actuator's force or torque (bluish green)
constexpr QRgb kLimit = 0xffd55e00;        ///< a limit the run must not cross (vermillion)
constexpr QRgb kReference = 0xff56b4e9;    ///< a reference to track (sky blue)
constexpr QRgb kPath = 0xffcc79a7;         ///< the path traced so far (reddish purple)
constexpr QRgb kText = 0xff2b2f36;         ///< labels

/// A font for labels whose pixel size follows the viewport's height (readable from 200 px
/// to full screen): about 1/28 of the height, between 11 and 18 px.
QFont LabelFont(const QRectF& viewport);

/// A straight arrow from `from` to `to` (pixels) with a filled head `head_px` long; nothing
/// when the arrow is shorter than a pixel.
void DrawArrow(QPainter& painter, const QPointF& from, const QPointF& to, const QColor& colour,
               double width_px, double head_px);

/// "t = 1.23 s" in the viewport's top-left corner.
void DrawTime(QPainter& painter, const QRectF& viewport, double t);

/// A message centred in the viewport (e.g. the run diverged).
void DrawMessage(QPainter& painter, const QRectF& viewport, const QString& message);

/// True when all `count` values are finite.
bool AllFinite(const double* values, int count);

}  // namespace bps::widgets::drawing_style
