// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "Scene_cross_field_item.h"

#include <CGAL/Three/Edge_container.h>
#include <CGAL/Three/Three.h>
#include <CGAL/Three/Viewer_interface.h>
#include <CGAL/Qt/qglviewer.h>

#include <algorithm>
#include <limits>

using CGAL::Three::Edge_container;
using CGAL::Three::Viewer_interface;

Scene_cross_field_item::Scene_cross_field_item(std::vector<float> segments, std::size_t faces)
    : m_segments(std::move(segments)), m_faces(faces), m_line_width(1.5f)
{
  setRenderingMode(Wireframe);
  // one non-indexed container of line segments; the wide-line program where available
  setEdgeContainer(0, new Edge_container(CGAL::Three::Three::mainViewer()->isOpenGL_4_3()
                                             ? Viewer_interface::PROGRAM_SOLID_WIREFRAME
                                             : Viewer_interface::PROGRAM_NO_SELECTION,
                                         false));
  compute_bbox();
}

QString Scene_cross_field_item::toolTip() const
{
  return tr("<p><b>%1</b> (cross field)</p><p>%2 crosses, two segments each</p>").arg(name()).arg(m_faces);
}

void Scene_cross_field_item::compute_bbox() const
{
  if(m_segments.empty()) {
    setBbox(Bbox());
    return;
  }
  double lo[3], hi[3];
  std::fill(lo, lo + 3, (std::numeric_limits<double>::max)());
  std::fill(hi, hi + 3, -(std::numeric_limits<double>::max)());
  for(std::size_t i = 0; i < m_segments.size(); ++i) {
    lo[i % 3] = (std::min)(lo[i % 3], double(m_segments[i]));
    hi[i % 3] = (std::max)(hi[i % 3], double(m_segments[i]));
  }
  setBbox(Bbox(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]));
}

void Scene_cross_field_item::computeElements() const
{
  // the viewers draw coordinates shifted by their offset (large coordinates lose precision
  // in floats otherwise)
  const CGAL::qglviewer::Vec offset =
      static_cast<Viewer_interface*>(CGAL::QGLViewer::QGLViewerPool().first())->offset();
  m_buffer.resize(m_segments.size());
  for(std::size_t i = 0; i < m_segments.size(); ++i) m_buffer[i] = m_segments[i] + float(offset[int(i % 3)]);
  getEdgeContainer(0)->allocate(Edge_container::Vertices, m_buffer.data(),
                                static_cast<int>(m_buffer.size() * sizeof(float)));
  setBuffersFilled(true);
}

void Scene_cross_field_item::initializeBuffers(Viewer_interface* viewer) const
{
  getEdgeContainer(0)->initializeBuffers(viewer);
  getEdgeContainer(0)->setFlatDataSize(m_buffer.size());
  // m_buffer stays: a viewer created later uploads it too
}

void Scene_cross_field_item::drawEdges(Viewer_interface* viewer) const
{
  if(!visible()) return;
  if(!isInit(viewer)) initGL(viewer);
  if(!getBuffersFilled()) {
    computeElements();
    initializeBuffers(viewer);
    setBuffersInit(viewer, true);
  } else if(!getBuffersInit(viewer)) {
    initializeBuffers(viewer);
    setBuffersInit(viewer, true);
  }
  Edge_container* ec = getEdgeContainer(0);
  if(viewer->isOpenGL_4_3()) {
    ec->setViewport(QVector2D(GLfloat(viewer->width()), GLfloat(viewer->height())));
    ec->setWidth(m_line_width);
  }
  ec->setColor(color());
  ec->draw(viewer, true);
}

void Scene_cross_field_item::invalidateOpenGLBuffers()
{
  setBuffersFilled(false);
  getEdgeContainer(0)->reset_vbos(ALL);
  compute_bbox();
}
