// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The plugin of the package for CGAL's Polyhedron demo: a dock widget that designs the
// consistent cross field of the selected Surface_mesh item (with a mirror symmetry, a
// self-map file, or a second mesh and map files), shows its crosses and singularities, and
// adds its quad mesh to the scene.
//
// The computations (Cross_field_job.h) run in a worker thread on copies of the meshes; the
// window stays responsive, the progress callbacks of the package drive the progress bar, and
// the results are applied to the scene on the GUI thread when the worker is done. A
// cancellation takes effect at the next progress report of the package.
//
// The public slots are also the plugin's Qt Script interface (the demo names the plugin
// object `consistent_cross_fields_plugin` in its scripts); the test of the plugin uses them.

#include "Cross_field_job.h"
#include "Scene_cross_field_item.h"
#include "Scene_spheres_item.h"
#include "Scene_surface_mesh_item.h"
#include "ui_Consistent_cross_fields_dock_widget.h"

#include <CGAL/Three/Polyhedron_demo_plugin_helper.h>
#include <CGAL/Three/Scene_group_item.h>
#include <CGAL/Three/Three.h>
#include <CGAL/Three/Viewer_interface.h>
#include <CGAL/Qt/qglviewer.h>

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMainWindow>
#include <QPointer>
#include <QStatusBar>
#include <QTextStream>
#include <QThread>
#include <QTimer>

#include <atomic>
#include <map>
#include <memory>
#include <vector>

namespace CCFD = CGAL::Consistent_cross_fields::demo;
using CGAL::Three::Scene_group_item;
using CGAL::Three::Scene_interface;
using CGAL::Three::Three;

namespace {

/// The colour of a singular vertex of index `q`/4: +1/4 blue, -1/4 red, +1/2 green,
/// -1/2 orange, larger positive indices purple, larger negative ones yellow.
CGAL::IO::Color singularity_colour(int q)
{
  if(q == 1) return CGAL::IO::Color(20, 90, 255);
  if(q == -1) return CGAL::IO::Color(235, 25, 25);
  if(q == 2) return CGAL::IO::Color(0, 175, 60);
  if(q == -2) return CGAL::IO::Color(255, 150, 0);
  return q > 0 ? CGAL::IO::Color(160, 40, 210) : CGAL::IO::Color(230, 220, 0);
}

QString colour_name(const CGAL::IO::Color& c) { return QColor(c.red(), c.green(), c.blue()).name(); }

/// an index given in quarters, as a fraction: "+1/4", "-1/2", "+3/4", "+1"
QString index_text(int q)
{
  const QString sign = q > 0 ? "+" : "-";
  const int a = std::abs(q);
  if(a % 4 == 0) return sign + QString::number(a / 4);
  if(a % 2 == 0) return sign + QString("%1/2").arg(a / 2);
  return sign + QString("%1/4").arg(a);
}

QString json_string(const QString& s)
{
  QString out = "\"";
  for(const QChar c : s) {
    if(c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if(c == '\n')
      out += "\\n";
    else if(c.unicode() < 0x20) out += QString("\\u%1").arg(int(c.unicode()), 4, 16, QChar('0'));
    else out += c;
  }
  return out + "\"";
}

/// whether the item's mesh is still the one the field was designed on
bool same_mesh(const CCFD::Mesh& a, const CCFD::Mesh& b)
{
  if(a.number_of_vertices() != b.number_of_vertices() || a.number_of_faces() != b.number_of_faces()) return false;
  auto pa = a.vertices().begin();
  for(CCFD::Mesh::Vertex_index v : b.vertices()) {
    if(a.point(*pa) != b.point(v)) return false;
    ++pa;
  }
  return true;
}

} // namespace

/// The dock widget (from Consistent_cross_fields_dock_widget.ui).
class Consistent_cross_fields_dock : public QDockWidget, public Ui::Consistent_cross_fields_dock_widget
{
public:
  Consistent_cross_fields_dock(QWidget* parent) : QDockWidget(parent) { setupUi(this); }
};

/// The plugin. Its public slots are the Qt Script interface.
class Consistent_cross_fields_plugin : public QObject, public CGAL::Three::Polyhedron_demo_plugin_helper
{
  Q_OBJECT
  Q_INTERFACES(CGAL::Three::Polyhedron_demo_plugin_interface)
  Q_PLUGIN_METADATA(IID "com.geometryfactory.PolyhedronDemo.PluginInterface/1.0")

public:
  void init(QMainWindow* main_window, Scene_interface* scene_interface, Messages_interface*) override;
  bool applicable(QAction*) const override { return true; }
  QList<QAction*> actions() const override { return {m_show_dock}; }
  void closure() override;

public Q_SLOTS:
  /// Shows the dock widget (what the menu action does).
  void showDock();
  /// The map: "auto", "x", "y", "z" (mirror symmetries), "self-map", "pair" or "none".
  bool setMap(const QString& kind);
  void setSelfMapFile(const QString& path) { m_dock->selfMapEdit->setText(path); }
  /// The second mesh of a pair, by the name of its item.
  bool setSecondMesh(const QString& item_name);
  void setMapFiles(const QString& map12, const QString& map21)
  {
    m_dock->map12Edit->setText(map12);
    m_dock->map21Edit->setText(map21);
  }
  void setAlphaConsistency(double a) { m_dock->alphaConsistencySpinBox->setValue(a); }
  void setAlphaAlignment(double a) { m_dock->alphaAlignmentSpinBox->setValue(a); }
  /// 0: the full basis; K > 0: the first K Laplace-Beltrami eigenfunctions.
  void setBasisSize(int k);
  /// false (and unchanged) if the package was built without the unit-length variant
  bool setUnitLength(bool on);
  /// the target edge length of the quads in mesh units; 0: the default
  void setEdgeLength(double h) { m_dock->edgeLengthSpinBox->setValue(h); }

  /// Starts the design on the selected mesh; false if it cannot start (see lastError()).
  bool designCrossField();
  /// Starts the quadrangulation of the selected mesh (its field is designed first if it has
  /// none, or if the mesh changed since); false if it cannot start.
  bool quadrangulate();
  /// Stops the running computation at its next stage.
  void cancel();
  bool isRunning() const { return m_thread != nullptr; }
  /// Waits (processing events) until the running computation ends or `seconds` pass; true
  /// if the last computation succeeded.
  bool waitForJob(int seconds);
  QString lastError() const { return m_last_error; }
  /// The results of the last design and quadrangulation, as JSON, with `note` (e.g. the
  /// status of the script that asks) as its "note".
  QString lastReport(const QString& note = QString()) const;
  bool writeReport(const QString& path, const QString& note = QString()) const;
  /// Saves a picture of the main viewer (width x height pixels) as PNG.
  bool saveScreenshot(const QString& path, int width, int height);
  /// Saves a picture of the whole main window (with the dock widget) as PNG.
  bool saveWindowPicture(const QString& path);
  /// Looks at the scene along (x, y, z), the scene's bounding sphere filling the view;
  /// `zoom` > 1 comes closer. The z axis points up on the screen (the y axis when the view
  /// is along z), whatever the view before.
  void setView(double x, double y, double z, double zoom = 1.);

Q_SIGNALS:
  /// Emitted on the GUI thread when a computation ended and its results are in the scene.
  void jobFinished(bool success);

private Q_SLOTS:
  void refresh();
  void onItemAboutToBeDestroyed(CGAL::Three::Scene_item* item);
  void chooseFile(QLineEdit* edit, const QString& title);

private:
  /// A field the plugin designed, for the quadrangulation and to replace its display.
  struct Design_record
  {
    QPointer<Scene_surface_mesh_item> item;
    std::shared_ptr<const CCFD::Designed_field> field;
    QPointer<Scene_group_item> display;
  };

  /// What runs in the worker thread, and what it returns.
  struct Job
  {
    bool design = false, quads = false;
    CCFD::Design_request request;                        // if design
    std::shared_ptr<const CCFD::Designed_field> field;    // to quadrangulate (the designed one, if design)
    double edge_length = 0.;
    QPointer<Scene_surface_mesh_item> item, item2;
    std::atomic<bool> cancel{false};
    // results
    std::unique_ptr<CCFD::Design_result> design_result;
    std::unique_ptr<CCFD::Quad_result> quad_result;
    bool cancelled = false;
    std::string error;
  };

  Scene_surface_mesh_item* selectedMesh() const;
  const Design_record* designOf(const Scene_surface_mesh_item* item) const;
  bool prepareDesign(Job& job);
  bool start(std::shared_ptr<Job> job);
  void runInWorker(Job& job);
  void showProgress(const QString& stage, double fraction);
  void finish(std::shared_ptr<Job> job);
  void showField(Scene_surface_mesh_item* item, std::shared_ptr<const CCFD::Designed_field> field);
  void showQuads(Scene_surface_mesh_item* item, const CCFD::Quad_result& quads);
  bool fail(const QString& message);
  void updateLegend();

  QAction* m_show_dock = nullptr;
  Consistent_cross_fields_dock* m_dock = nullptr;
  QPointer<Scene_surface_mesh_item> m_mesh_item; // the mesh the dock works on
  std::vector<QPointer<Scene_surface_mesh_item> > m_second_candidates;
  std::vector<Design_record> m_designs;
  QThread* m_thread = nullptr;
  std::shared_ptr<Job> m_job;
  QElapsedTimer m_clock;
  bool m_last_success = false;
  QString m_last_error;
  QString m_design_json, m_quad_json; // the last results, for lastReport()
  QString m_design_html, m_quad_html; // and for the dock
};

// ---------------------------------------------------------------------------------------
// set-up

void Consistent_cross_fields_plugin::init(QMainWindow* main_window, Scene_interface* scene_interface,
                                          Messages_interface*)
{
  mw = main_window;
  scene = scene_interface;
  m_show_dock = new QAction(tr("Consistent Cross Fields and Quad Meshes"), mw);
  m_show_dock->setObjectName("actionConsistentCrossFields");
  m_show_dock->setProperty("subMenuName", "Triangulated Surface Mesh Remeshing");
  connect(m_show_dock, &QAction::triggered, this, &Consistent_cross_fields_plugin::showDock);

  m_dock = new Consistent_cross_fields_dock(mw);
  m_dock->setObjectName("consistentCrossFieldsDock");
  m_dock->setVisible(false);
  addDockWidget(m_dock);

  if(!CCFD::unit_length_available()) {
    m_dock->unitLengthCheckBox->setEnabled(false);
    m_dock->unitLengthCheckBox->setToolTip(
        tr("Not available: the package was built without Ceres (CMake option "
           "CGAL_CONSISTENT_CROSS_FIELDS_WITH_CERES)"));
  }
  const CCFD::Design_parameters defaults = CCFD::default_design_parameters();
  m_dock->alphaConsistencySpinBox->setValue(defaults.alpha_consistency);
  m_dock->alphaAlignmentSpinBox->setValue(defaults.alpha_alignment);
  m_dock->progressBar->setRange(0, 100);
  m_dock->progressBar->setValue(0);
  updateLegend();

  connect(m_dock->designButton, &QPushButton::clicked, this, [this]() { designCrossField(); });
  connect(m_dock->quadButton, &QPushButton::clicked, this, [this]() { quadrangulate(); });
  connect(m_dock->cancelButton, &QPushButton::clicked, this, &Consistent_cross_fields_plugin::cancel);
  connect(m_dock->mapComboBox, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          &Consistent_cross_fields_plugin::refresh);
  connect(m_dock->basisComboBox, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          &Consistent_cross_fields_plugin::refresh);
  connect(m_dock->selfMapButton, &QToolButton::clicked, this,
          [this]() { chooseFile(m_dock->selfMapEdit, tr("Self-map of the mesh")); });
  connect(m_dock->map12Button, &QToolButton::clicked, this,
          [this]() { chooseFile(m_dock->map12Edit, tr("Map from the selected mesh to the second mesh")); });
  connect(m_dock->map21Button, &QToolButton::clicked, this,
          [this]() { chooseFile(m_dock->map21Edit, tr("Map from the second mesh to the selected mesh")); });

  QObject* s = Three::connectableScene();
  connect(s, SIGNAL(itemIndexSelected(int)), this, SLOT(refresh()));
  connect(s, SIGNAL(newItem(int)), this, SLOT(refresh()));
  connect(s, SIGNAL(itemAboutToBeDestroyed(CGAL::Three::Scene_item*)), this,
          SLOT(onItemAboutToBeDestroyed(CGAL::Three::Scene_item*)));
  refresh();
}

void Consistent_cross_fields_plugin::showDock()
{
  m_dock->show();
  m_dock->raise();
  refresh();
}

void Consistent_cross_fields_plugin::closure()
{
  if(m_thread) {
    cancel();
    m_thread->wait();
  }
  m_dock->hide();
}

void Consistent_cross_fields_plugin::updateLegend()
{
  QString legend = tr("Singularities (index):");
  for(int q : {1, -1, 2, -2, 3, -3})
    legend += QString(" <span style=\"color:%1\">&#9679;</span>&nbsp;%2%3")
                  .arg(colour_name(singularity_colour(q)))
                  .arg(std::abs(q) >= 3 ? (q > 0 ? QString("&ge;+3/4") : QString("&le;-3/4")) : index_text(q))
                  .arg(q == -3 ? "" : ",");
  m_dock->legendLabel->setText(legend);
}

void Consistent_cross_fields_plugin::chooseFile(QLineEdit* edit, const QString& title)
{
  const QString path = QFileDialog::getOpenFileName(mw, title, QFileInfo(edit->text()).path(),
                                                    tr("Map files (*.map *.txt);;All files (*)"));
  if(!path.isEmpty()) edit->setText(path);
}

// ---------------------------------------------------------------------------------------
// the state of the dock

Scene_surface_mesh_item* Consistent_cross_fields_plugin::selectedMesh() const
{
  return qobject_cast<Scene_surface_mesh_item*>(scene->item(scene->mainSelectionIndex()));
}

/// Follows the selection (a selected Surface_mesh item becomes the mesh of the dock; other
/// selections keep it) and enables the widgets that the current choices use.
void Consistent_cross_fields_plugin::refresh()
{
  if(Scene_surface_mesh_item* s = selectedMesh()) m_mesh_item = s;
  Ui::Consistent_cross_fields_dock_widget& ui = *m_dock;
  if(m_mesh_item) {
    const CCFD::Mesh& m = *m_mesh_item->face_graph();
    ui.meshLabel->setText(tr("%1 (%2 vertices, %3 faces)").arg(m_mesh_item->name()).arg(m.number_of_vertices())
                              .arg(m.number_of_faces()));
    ui.edgeLengthSpinBox->setSpecialValueText(tr("default (%1)").arg(CCFD::default_edge_length(m), 0, 'g', 4));
  } else {
    ui.meshLabel->setText(tr("(select a triangle mesh)"));
    ui.edgeLengthSpinBox->setSpecialValueText(tr("default"));
  }

  // the candidates for the second mesh of a pair: the other Surface_mesh items
  Scene_surface_mesh_item* second = nullptr;
  const int current = ui.secondMeshComboBox->currentIndex();
  if(current >= 0 && current < int(m_second_candidates.size())) second = m_second_candidates[current];
  m_second_candidates.clear();
  ui.secondMeshComboBox->blockSignals(true);
  ui.secondMeshComboBox->clear();
  for(Scene_interface::Item_id i = 0; i < scene->numberOfEntries(); ++i) {
    Scene_surface_mesh_item* it = qobject_cast<Scene_surface_mesh_item*>(scene->item(i));
    if(!it || it == m_mesh_item) continue;
    m_second_candidates.emplace_back(it);
    ui.secondMeshComboBox->addItem(it->name());
    if(it == second) ui.secondMeshComboBox->setCurrentIndex(ui.secondMeshComboBox->count() - 1);
  }
  ui.secondMeshComboBox->blockSignals(false);

  const int map = ui.mapComboBox->currentIndex();
  const bool self_map = map == 4, pair = map == 5, none = map == 6;
  for(QWidget* w : {static_cast<QWidget*>(ui.selfMapCaption), static_cast<QWidget*>(ui.selfMapEdit),
                    static_cast<QWidget*>(ui.selfMapButton)})
    w->setEnabled(self_map);
  for(QWidget* w : {static_cast<QWidget*>(ui.secondMeshCaption), static_cast<QWidget*>(ui.secondMeshComboBox),
                    static_cast<QWidget*>(ui.map12Caption), static_cast<QWidget*>(ui.map12Edit),
                    static_cast<QWidget*>(ui.map12Button), static_cast<QWidget*>(ui.map21Caption),
                    static_cast<QWidget*>(ui.map21Edit), static_cast<QWidget*>(ui.map21Button)})
    w->setEnabled(pair);
  ui.alphaConsistencySpinBox->setEnabled(!none);
  ui.basisSizeSpinBox->setEnabled(ui.basisComboBox->currentIndex() == 1);
  const bool idle = m_thread == nullptr;
  ui.designButton->setEnabled(idle && m_mesh_item);
  ui.quadButton->setEnabled(idle && m_mesh_item);
  ui.cancelButton->setEnabled(!idle);
}

void Consistent_cross_fields_plugin::onItemAboutToBeDestroyed(CGAL::Three::Scene_item* item)
{
  if(item == m_mesh_item) m_mesh_item = nullptr;
  // the records of erased meshes go at the next result (their QPointers become null)
  for(Design_record& r : m_designs)
    if(r.item == item) r.item = nullptr;
  QTimer::singleShot(0, this, &Consistent_cross_fields_plugin::refresh);
}

bool Consistent_cross_fields_plugin::setMap(const QString& kind)
{
  const QStringList kinds = {"auto", "x", "y", "z", "self-map", "pair", "none"};
  const int i = kinds.indexOf(kind);
  if(i < 0) return fail(tr("setMap: '%1' is not one of %2").arg(kind, kinds.join(", ")));
  m_dock->mapComboBox->setCurrentIndex(i);
  return true;
}

bool Consistent_cross_fields_plugin::setSecondMesh(const QString& item_name)
{
  refresh();
  for(std::size_t i = 0; i < m_second_candidates.size(); ++i)
    if(m_second_candidates[i] && m_second_candidates[i]->name() == item_name) {
      m_dock->secondMeshComboBox->setCurrentIndex(int(i));
      return true;
    }
  return fail(tr("setSecondMesh: no other Surface_mesh item is named '%1'").arg(item_name));
}

void Consistent_cross_fields_plugin::setBasisSize(int k)
{
  m_dock->basisComboBox->setCurrentIndex(k > 0 ? 1 : 0);
  if(k > 0) m_dock->basisSizeSpinBox->setValue(k);
}

bool Consistent_cross_fields_plugin::setUnitLength(bool on)
{
  if(!m_dock->unitLengthCheckBox->isEnabled()) return !on;
  m_dock->unitLengthCheckBox->setChecked(on);
  return true;
}

bool Consistent_cross_fields_plugin::fail(const QString& message)
{
  m_last_error = message;
  m_last_success = false;
  m_dock->statusLabel->setText(QString("<span style=\"color:#c00000\">%1</span>").arg(message.toHtmlEscaped()));
  Three::warning(message);
  return false;
}

const Consistent_cross_fields_plugin::Design_record*
Consistent_cross_fields_plugin::designOf(const Scene_surface_mesh_item* item) const
{
  for(const Design_record& r : m_designs)
    if(r.item == item && r.field && same_mesh(*r.field->mesh, *item->face_graph())) return &r;
  return nullptr;
}

// ---------------------------------------------------------------------------------------
// starting a computation

/// Fills the design request of `job` from the dock; false (with the message shown) if the
/// choices are incomplete or a mesh cannot be used.
bool Consistent_cross_fields_plugin::prepareDesign(Job& job)
{
  const Ui::Consistent_cross_fields_dock_widget& ui = *m_dock;
  CCFD::Design_request& r = job.request;
  static const CCFD::Map_source sources[] = {
      CCFD::Map_source::symmetry_auto, CCFD::Map_source::symmetry_x,    CCFD::Map_source::symmetry_y,
      CCFD::Map_source::symmetry_z,    CCFD::Map_source::self_map_file, CCFD::Map_source::pair_map_files,
      CCFD::Map_source::none};
  r.map = sources[ui.mapComboBox->currentIndex()];
  r.parameters.alpha_consistency = ui.alphaConsistencySpinBox->value();
  r.parameters.alpha_alignment = ui.alphaAlignmentSpinBox->value();
  r.parameters.basis_size = ui.basisComboBox->currentIndex() == 1 ? ui.basisSizeSpinBox->value() : 0;
  r.parameters.unit_length = ui.unitLengthCheckBox->isEnabled() && ui.unitLengthCheckBox->isChecked();
  r.self_map_file = ui.selfMapEdit->text().trimmed().toStdString();
  r.map12_file = ui.map12Edit->text().trimmed().toStdString();
  r.map21_file = ui.map21Edit->text().trimmed().toStdString();
  if(r.map == CCFD::Map_source::self_map_file && r.self_map_file.empty() && r.parameters.alpha_consistency > 0.)
    return fail(tr("Choose a self-map file (or another map)."));
  job.item = m_mesh_item;
  r.name = m_mesh_item->name().toStdString();
  try {
    r.mesh = CCFD::prepared_copy(*m_mesh_item->face_graph(), r.name);
    if(r.map == CCFD::Map_source::pair_map_files) {
      const int i = ui.secondMeshComboBox->currentIndex();
      if(i < 0 || i >= int(m_second_candidates.size()) || !m_second_candidates[i])
        return fail(tr("Choose the second mesh of the pair (load it first)."));
      if(r.parameters.alpha_consistency > 0. && r.map12_file.empty() && r.map21_file.empty())
        return fail(tr("Choose a map file between the two meshes (a missing direction is derived)."));
      job.item2 = m_second_candidates[i];
      r.name2 = job.item2->name().toStdString();
      r.mesh2 = CCFD::prepared_copy(*job.item2->face_graph(), r.name2);
    }
  } catch(const std::exception& e) {
    return fail(QString::fromStdString(e.what()));
  }
  job.design = true;
  return true;
}

bool Consistent_cross_fields_plugin::designCrossField()
{
  if(m_thread) return fail(tr("A computation is running."));
  refresh(); // the current selection
  if(!m_mesh_item) return fail(tr("Select a triangle mesh (a Surface_mesh item) first."));
  auto job = std::make_shared<Job>();
  if(!prepareDesign(*job)) return false;
  return start(job);
}

bool Consistent_cross_fields_plugin::quadrangulate()
{
  if(m_thread) return fail(tr("A computation is running."));
  refresh(); // the current selection
  if(!m_mesh_item) return fail(tr("Select a triangle mesh (a Surface_mesh item) first."));
  auto job = std::make_shared<Job>();
  job->quads = true;
  job->item = m_mesh_item;
  job->edge_length = m_dock->edgeLengthSpinBox->value();
  if(const Design_record* r = designOf(m_mesh_item)) job->field = r->field;
  else if(!prepareDesign(*job)) return false;
  return start(job);
}

bool Consistent_cross_fields_plugin::start(std::shared_ptr<Job> job)
{
  m_job = job;
  m_last_error.clear();
  m_clock.start();
  m_dock->statusLabel->setText(tr("Starting ..."));
  m_dock->progressBar->setRange(0, 0); // busy until the first report with a fraction
  m_thread = QThread::create([this, job]() { runInWorker(*job); });
  connect(m_thread, &QThread::finished, this, [this, job]() { finish(job); });
  m_thread->start();
  refresh();
  return true;
}

/// In the worker thread: the design and/or the quadrangulation. Touches nothing of the
/// scene; the progress goes to the GUI thread as queued calls.
void Consistent_cross_fields_plugin::runInWorker(Job& job)
{
  const CCFD::Progress_callback progress = [this, &job](const std::string& stage, double fraction) {
    if(job.cancel) throw CCFD::Job_cancelled();
    const QString s = QString::fromStdString(stage);
    QMetaObject::invokeMethod(this, [this, s, fraction]() { showProgress(s, fraction); }, Qt::QueuedConnection);
  };
  try {
    if(job.design) {
      job.design_result = std::make_unique<CCFD::Design_result>(CCFD::run_design(job.request, progress));
      job.field = job.design_result->fields.front();
    }
    if(job.quads)
      job.quad_result = std::make_unique<CCFD::Quad_result>(CCFD::run_quad_mesh(*job.field, job.edge_length, progress));
  } catch(const CCFD::Job_cancelled&) {
    job.cancelled = true;
  } catch(const std::bad_alloc&) {
    job.error = "out of memory";
  } catch(const std::exception& e) {
    job.error = e.what();
  } catch(...) {
    job.error = "unknown error";
  }
}

void Consistent_cross_fields_plugin::showProgress(const QString& stage, double fraction)
{
  if(!m_thread) return; // a report that arrived after the end
  const QString text = tr("[%1 s] %2 ...").arg(m_clock.elapsed() / 1000., 0, 'f', 1).arg(stage);
  m_dock->statusLabel->setText(text);
  if(fraction > 0.) {
    m_dock->progressBar->setRange(0, 100);
    m_dock->progressBar->setValue(int(100. * fraction));
  } else {
    m_dock->progressBar->setRange(0, 0);
  }
  mw->statusBar()->showMessage(tr("Consistent cross fields: %1").arg(text));
}

void Consistent_cross_fields_plugin::cancel()
{
  if(m_job) m_job->cancel = true;
  if(m_thread) m_dock->statusLabel->setText(tr("Cancelling at the next stage ..."));
}

// ---------------------------------------------------------------------------------------
// results, on the GUI thread

void Consistent_cross_fields_plugin::finish(std::shared_ptr<Job> job)
{
  m_thread->deleteLater();
  m_thread = nullptr;
  m_job.reset();
  m_dock->progressBar->setRange(0, 100);
  m_dock->progressBar->setValue(0);
  mw->statusBar()->clearMessage();
  const double seconds = m_clock.elapsed() / 1000.;
  if(job->cancelled) {
    fail(tr("Cancelled."));
  } else if(!job->error.empty()) {
    fail(tr("Failed: %1").arg(QString::fromStdString(job->error)));
  } else {
    m_last_success = true;
    if(job->design_result) {
      QString result;
      const CCFD::Design_result& d = *job->design_result;
      const QPointer<Scene_surface_mesh_item> items[2] = {job->item, job->item2};
      QStringList json;
      for(std::size_t k = 0; k < d.fields.size(); ++k) {
        const CCFD::Designed_field& f = *d.fields[k];
        std::map<int, int> by_index;
        for(const CCFD::Singular_point& s : f.singularities) ++by_index[s.index_quarters];
        QString counts, json_counts;
        for(const auto& c : by_index) {
          counts += QString(" <span style=\"color:%1\">%2&times;%3</span>")
                        .arg(colour_name(singularity_colour(c.first)))
                        .arg(c.second)
                        .arg(index_text(c.first));
          json_counts += QString("%1\"%2\": %3").arg(json_counts.isEmpty() ? "" : ", ").arg(c.first / 4.).arg(c.second);
        }
        const QString name = items[k] ? items[k]->name() : tr("(deleted)");
        const bool closed = f.boundary_vertices == 0;
        result += tr("<b>%1</b>: %2 singularities:%3; index sum %4%5<br>")
                      .arg(name.toHtmlEscaped())
                      .arg(f.singularities.size())
                      .arg(counts)
                      .arg(f.index_sum_quarters / 4.)
                      .arg(closed ? tr(" (Euler characteristic %1)").arg(f.euler_characteristic) : QString());
        json << QString("{\"mesh\": %1, \"vertices\": %2, \"faces\": %3, \"euler_characteristic\": %4, "
                        "\"boundary_vertices\": %5, \"singularities\": %6, \"index_sum\": %7, \"by_index\": {%8}, "
                        "\"displayed_crosses\": %9, \"displayed_singularities\": %10}")
                    .arg(json_string(name))
                    .arg(f.mesh->number_of_vertices())
                    .arg(f.mesh->number_of_faces())
                    .arg(f.euler_characteristic)
                    .arg(f.boundary_vertices)
                    .arg(f.singularities.size())
                    .arg(f.index_sum_quarters / 4.)
                    .arg(json_counts)
                    .arg(f.cross_segments.size() / 12)
                    .arg(items[k] ? int(f.singularities.size()) : 0);
        if(items[k]) showField(items[k], d.fields[k]);
      }
      result += tr("Map: %1; solver residual %2 after %3 iterations; %4 s.<br>")
                    .arg(QString::fromStdString(d.map_description).toHtmlEscaped())
                    .arg(d.solver_residual, 0, 'g', 3)
                    .arg(d.solver_iterations)
                    .arg(d.seconds, 0, 'f', 2);
      m_design_html = result;
      m_quad_html.clear(); // of an earlier field
      m_design_json = QString("{\"map\": %1, \"seconds\": %2, \"solver_residual\": %3, \"fields\": [%4]}")
                          .arg(json_string(QString::fromStdString(d.map_description)))
                          .arg(d.seconds)
                          .arg(d.solver_residual)
                          .arg(json.join(", "));
    }
    if(job->quad_result && job->item) {
      const CCFD::Quad_result& q = *job->quad_result;
      showQuads(job->item, q);
      m_quad_html = tr("<b>Quad mesh</b> (%7 layout): %1 quads, %2 vertices, %3 irregular; edge length %4; %5 (%6 s)")
                    .arg(q.quads->number_of_faces())
                    .arg(q.quads->number_of_vertices())
                    .arg(q.irregular_vertices)
                    .arg(q.edge_length, 0, 'g', 4)
                    .arg(q.valid ? tr("valid")
                                          : tr("<span style=\"color:#c06000\">not valid: %1</span>")
                                                .arg(QString::fromStdString(q.message).toHtmlEscaped()))
                    .arg(q.seconds, 0, 'f', 2)
                    .arg(QString::fromStdString(q.layout));
    }
    m_dock->resultLabel->setText(m_design_html + m_quad_html);
    m_dock->statusLabel->setText(tr("Done in %1 s.").arg(seconds, 0, 'f', 1));
    Three::information(tr("Consistent cross fields: done in %1 s.").arg(seconds, 0, 'f', 1));
  }
  refresh();
  Q_EMIT jobFinished(m_last_success);
}

/// Shows a field as a group "<mesh> cross field" of two items, the crosses and the
/// singularities (spheres coloured by index), replacing the earlier display of that mesh.
void Consistent_cross_fields_plugin::showField(Scene_surface_mesh_item* item,
                                               std::shared_ptr<const CCFD::Designed_field> field)
{
  m_designs.erase(std::remove_if(m_designs.begin(), m_designs.end(), [](const Design_record& r) { return !r.item; }),
                  m_designs.end());
  auto record = std::find_if(m_designs.begin(), m_designs.end(), [item](const Design_record& r) { return r.item == item; });
  if(record == m_designs.end()) record = m_designs.insert(m_designs.end(), Design_record{item, nullptr, nullptr});
  if(QPointer<Scene_group_item> old = record->display) {
    record->display = nullptr;
    scene->erase(scene->item_id(old)); // with its children
  }
  record->field = field;

  auto* group = new Scene_group_item(tr("%1 cross field").arg(item->name()));
  auto* crosses = new Scene_cross_field_item(field->cross_segments, field->cross_segments.size() / 12);
  crosses->setName(tr("%1 crosses").arg(item->name()));
  crosses->setColor(QColor(30, 30, 30));

  // spheres at the singular vertices, shifted like every drawn coordinate by the offset
  auto* spheres = new Scene_spheres_item(group, 0, false, false);
  spheres->setName(tr("%1 singularities (%2)").arg(item->name()).arg(field->singularities.size()));
  spheres->setRenderingMode(Gouraud);
  const CGAL::qglviewer::Vec offset = Three::mainViewer()->offset();
  const double radius = 2.2 * field->arm_length;
  for(const CCFD::Singular_point& s : field->singularities)
    spheres->add_sphere(Scene_spheres_item::Sphere(CCFD::Kernel::Point_3(s.position[0] + offset.x, s.position[1] + offset.y,
                                                                         s.position[2] + offset.z),
                                                   radius * radius),
                        0, singularity_colour(s.index_quarters));
  spheres->setToolTip(tr("Singular vertices of the cross field, coloured by index"));

  scene->addItem(group);
  scene->addItem(crosses);
  scene->changeGroup(crosses, group);
  scene->addItem(spheres);
  scene->changeGroup(spheres, group);
  for(CGAL::QGLViewer* v : CGAL::QGLViewer::QGLViewerPool())
    spheres->gl_initialization(static_cast<CGAL::Three::Viewer_interface*>(v));
  record->display = group;
  // the mesh under its field: flat and light grey, so that the crosses and the colours of
  // the singularities stand out (the Geometric Objects list changes it back)
  item->setRenderingMode(Flat);
  item->setColor(QColor(175, 175, 175));
  item->setVisible(true);
  scene->itemChanged(item);
  scene->setSelectedItem(scene->item_id(item)); // the mesh stays the one the dock works on
}

/// Adds the quad mesh as a new Surface_mesh item "<mesh> quads" and hides the triangle mesh
/// and its field (they would cover each other).
void Consistent_cross_fields_plugin::showQuads(Scene_surface_mesh_item* item, const CCFD::Quad_result& quads)
{
  auto* quad_item = new Scene_surface_mesh_item(*quads.quads);
  quad_item->setName(tr("%1 quads").arg(item->name()));
  quad_item->setColor(QColor(120, 170, 230));
  quad_item->setRenderingMode(FlatPlusEdges);
  int non_quads = 0;
  for(auto f : quad_item->face_graph()->faces()) non_quads += (quad_item->face_graph()->degree(f) != 4);
  scene->addItem(quad_item);
  item->setVisible(false);
  for(const Design_record& r : m_designs)
    if(r.item == item && r.display) r.display->setVisible(false);
  scene->setSelectedItem(scene->item_id(item));
  const CCFD::Mesh& m = *quad_item->face_graph();
  m_quad_json = QString("{\"mesh\": %1, \"faces\": %2, \"vertices\": %3, \"non_quad_faces\": %4, "
                        "\"euler_characteristic\": %5, \"irregular_vertices\": %6, \"edge_length\": %7, "
                        "\"valid\": %8, \"message\": %9, \"seconds\": %10, \"layout\": %11}")
                    .arg(json_string(quad_item->name()))
                    .arg(m.number_of_faces())
                    .arg(m.number_of_vertices())
                    .arg(non_quads)
                    .arg(int(m.number_of_vertices()) - int(m.number_of_edges()) + int(m.number_of_faces()))
                    .arg(quads.irregular_vertices)
                    .arg(quads.edge_length)
                    .arg(quads.valid ? "true" : "false")
                    .arg(json_string(QString::fromStdString(quads.message)))
                    .arg(quads.seconds)
                    .arg(json_string(QString::fromStdString(quads.layout)));
}

// ---------------------------------------------------------------------------------------
// scripting helpers

bool Consistent_cross_fields_plugin::waitForJob(int seconds)
{
  if(m_thread) {
    QEventLoop loop;
    connect(this, &Consistent_cross_fields_plugin::jobFinished, &loop, &QEventLoop::quit);
    QTimer::singleShot(seconds * 1000, &loop, &QEventLoop::quit);
    loop.exec();
    if(m_thread) return fail(tr("waitForJob: still running after %1 s").arg(seconds));
  }
  // let the viewers draw the new items
  QApplication::processEvents();
  return m_last_success;
}

QString Consistent_cross_fields_plugin::lastReport(const QString& note) const
{
  return QString("{\n  \"design\": %1,\n  \"quads\": %2,\n  \"unit_length_available\": %3,\n  \"last_error\": %4,\n"
                 "  \"note\": %5\n}\n")
      .arg(m_design_json.isEmpty() ? "null" : m_design_json)
      .arg(m_quad_json.isEmpty() ? "null" : m_quad_json)
      .arg(CCFD::unit_length_available() ? "true" : "false")
      .arg(json_string(m_last_error))
      .arg(json_string(note));
}

bool Consistent_cross_fields_plugin::writeReport(const QString& path, const QString& note) const
{
  QFile file(path);
  if(!file.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text)) return false;
  QTextStream(&file) << lastReport(note);
  return file.error() == QFile::NoError;
}

bool Consistent_cross_fields_plugin::saveScreenshot(const QString& path, int width, int height)
{
  QApplication::processEvents();
  CGAL::Three::Viewer_interface* viewer = Three::mainViewer();
  QFile::remove(path);
  viewer->saveSnapshot(path, width, height, true, 1., CGAL::qglviewer::CURRENT_BACKGROUND);
  return QFileInfo(path).size() > 0;
}

bool Consistent_cross_fields_plugin::saveWindowPicture(const QString& path)
{
  QApplication::processEvents();
  QFile::remove(path);
  return mw->grab().save(path, "PNG");
}

void Consistent_cross_fields_plugin::setView(double x, double y, double z, double zoom)
{
  CGAL::Three::Viewer_interface* viewer = Three::mainViewer();
  CGAL::qglviewer::Camera* camera = viewer->camera();
  // the up vector first: setting it turns the view direction, setting the direction keeps
  // the up vector as close as it can
  const CGAL::qglviewer::Vec direction(x, y, z);
  const bool along_z = std::abs(z) > 0.99 * direction.norm();
  camera->setUpVector(along_z ? CGAL::qglviewer::Vec(0., 1., 0.) : CGAL::qglviewer::Vec(0., 0., 1.));
  camera->setViewDirection(direction);
  camera->fitSphere(camera->sceneCenter(), camera->sceneRadius() / (zoom > 0. ? zoom : 1.));
  viewer->update();
}

#include "Consistent_cross_fields_plugin.moc"
