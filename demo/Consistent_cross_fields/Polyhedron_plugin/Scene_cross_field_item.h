// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A scene item of the Polyhedron demo that draws a cross field: two line segments per face,
// the four arms of its cross, in the item's colour.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_DEMO_SCENE_CROSS_FIELD_ITEM_H
#define CGAL_CONSISTENT_CROSS_FIELDS_DEMO_SCENE_CROSS_FIELD_ITEM_H

#include <CGAL/Three/Scene_item_rendering_helper.h>

#include <vector>

/// The crosses of a cross field as line segments (rendering mode Wireframe). The segments
/// are given once, as world coordinates; the item keeps them, uploads them to the viewers
/// and draws them with the demo's wide-line program where OpenGL 4.3 has it.
class Scene_cross_field_item : public CGAL::Three::Scene_item_rendering_helper
{
  Q_OBJECT
public:
  /// `segments`: 6 floats per segment (its two end points), world coordinates;
  /// `faces`: the number of crosses (for the tool tip)
  Scene_cross_field_item(std::vector<float> segments, std::size_t faces);

  Scene_item* clone() const override { return nullptr; }
  QString toolTip() const override;
  bool isFinite() const override { return true; }
  bool isEmpty() const override { return m_segments.empty(); }
  bool supportsRenderingMode(RenderingMode m) const override { return m == Wireframe; }
  void compute_bbox() const override;
  void drawEdges(CGAL::Three::Viewer_interface* viewer) const override;
  void invalidateOpenGLBuffers() override;
  void computeElements() const override;
  void initializeBuffers(CGAL::Three::Viewer_interface* viewer) const override;

  /// the width of the segments in pixels (wide lines need OpenGL 4.3)
  void setLineWidth(float w) { m_line_width = w; }

private:
  std::vector<float> m_segments;       // world coordinates
  mutable std::vector<float> m_buffer; // shifted by the viewer's offset, until uploaded
  std::size_t m_faces;
  float m_line_width;
};

#endif
