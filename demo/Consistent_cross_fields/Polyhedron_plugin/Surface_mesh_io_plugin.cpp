// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The mesh loader of the trimmed Polyhedron demo that the package builds: reads OFF, OBJ,
// PLY and STL files into Surface_mesh items, and saves Surface_mesh items (the quad
// meshes) in these formats.
//
// It stands in for the demo's own loader (`off_plugin`), which needs the polygon soup and
// point set items (three large libraries) for what the plugin of the package does not use.
// It reads with CGAL's FaceGraph readers, which repair nothing: the vertices and faces keep
// the order of the file, as the map files of the package require (SPEC 8); a file that is
// not a valid polygon mesh is refused, with a message.

#include "Scene_surface_mesh_item.h"

#include <CGAL/Three/Polyhedron_demo_io_plugin_interface.h>
#include <CGAL/Three/Three.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <QObject>

#include <memory>

/// The loader: one Surface_mesh item per file.
class Consistent_cross_fields_mesh_io_plugin : public QObject, public CGAL::Three::Polyhedron_demo_io_plugin_interface
{
  Q_OBJECT
  Q_INTERFACES(CGAL::Three::Polyhedron_demo_io_plugin_interface)
  Q_PLUGIN_METADATA(IID "com.geometryfactory.PolyhedronDemo.IOPluginInterface/1.90")

public:
  QString name() const override { return "consistent_cross_fields_mesh_io_plugin"; }
  QString nameFilters() const override
  {
    return "OFF files (*.off);;Wavefront OBJ (*.obj);;PLY files (*.ply);;STL files (*.stl)";
  }
  bool canLoad(QFileInfo) const override { return true; }
  bool isDefaultLoader(const QString& suffix) const override { return supported(suffix); }
  bool isDefaultLoader(const CGAL::Three::Scene_item* item) const override
  {
    return qobject_cast<const Scene_surface_mesh_item*>(item) != nullptr;
  }

  QList<CGAL::Three::Scene_item*> load(QFileInfo fileinfo, bool& ok, bool add_to_scene = true) override
  {
    ok = false;
    if(!supported(fileinfo.suffix())) return {};
    auto mesh = std::make_unique<SMesh>();
    if(!CGAL::IO::read_polygon_mesh(fileinfo.filePath().toStdString(), *mesh) || mesh->is_empty()) {
      CGAL::Three::Three::warning(tr("%1 is not a polygon mesh that can be read as it is (empty, malformed, or "
                                     "not manifold)")
                                      .arg(fileinfo.filePath()));
      return {};
    }
    auto* item = new Scene_surface_mesh_item(mesh.release());
    item->setName(fileinfo.completeBaseName());
    ok = true;
    if(add_to_scene) CGAL::Three::Three::scene()->addItem(item);
    return {item};
  }

  bool canSave(const CGAL::Three::Scene_item* item) override
  {
    return qobject_cast<const Scene_surface_mesh_item*>(item) != nullptr;
  }

  bool save(QFileInfo fileinfo, QList<CGAL::Three::Scene_item*>& items) override
  {
    const Scene_surface_mesh_item* item =
        items.empty() ? nullptr : qobject_cast<const Scene_surface_mesh_item*>(items.front());
    if(!item || !supported(fileinfo.suffix())) return false;
    // 17 significant digits: the doubles read back exactly
    if(!CGAL::IO::write_polygon_mesh(fileinfo.filePath().toStdString(), *item->face_graph(),
                                     CGAL::parameters::stream_precision(17)))
      return false;
    items.pop_front();
    return true;
  }

private:
  static bool supported(const QString& suffix)
  {
    const QString s = suffix.toLower();
    return s == "off" || s == "obj" || s == "ply" || s == "stl";
  }
};

#include "Surface_mesh_io_plugin.moc"
