// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pqDualVisibilityPanel.h"

#include "pqDualVisibilityPanelTest.h"

#include <pqActiveObjects.h>
#include <pqApplicationCore.h>
#include <pqDataRepresentation.h>
#include <pqOutputPort.h>
#include <pqTransferFunctionWidget.h>
#include <pqUndoStack.h>
#include <pqView.h>

#include <vtkAbstractArray.h>
#include <vtkAlgorithm.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkEventQtSlotConnect.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMProxy.h>
#include <vtkSMSessionProxyManager.h>
#include <vtkSMSourceProxy.h>
#include <vtkSMViewProxy.h>
#include <vtkScalarsToColors.h>
#include <vtkTable.h>

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
constexpr const char* DualRepresentationType = "Dual Visibility Volume";
// Display properties per modality: opacity function, colour map.
constexpr const char* OpacityProperty[2] = { "ScalarOpacityFunction", "PETScalarOpacityFunction" };
constexpr const char* ColorProperty[2] = { "LookupTable", "PETLookupTable" };
constexpr const char* DefaultName[2] = { "CT", "PET" };
constexpr const char* Units[2] = { "HU", "SUV" };

bool IsDualDisplay(vtkSMProxy* proxy)
{
  if (!proxy || !proxy->GetProperty("Representation") ||
    !proxy->GetProperty("PETScalarOpacityFunction"))
  {
    return false;
  }
  const char* type = vtkSMPropertyHelper(proxy, "Representation").GetAsString();
  return type && QString(type) == DualRepresentationType;
}

vtkDataArray* Column(vtkTable* table, const QString& name)
{
  return table ? vtkDataArray::SafeDownCast(table->GetColumnByName(name.toUtf8().data())) : nullptr;
}

QString Number(double value)
{
  return QString::number(value, 'g', 6);
}
} // namespace

//-----------------------------------------------------------------------------
pqDualVisibilityPanel::pqDualVisibilityPanel(
  const QString& title, QWidget* parent, Qt::WindowFlags flags)
  : Superclass(title, parent, flags)
{
  this->constructor();
}

//-----------------------------------------------------------------------------
pqDualVisibilityPanel::pqDualVisibilityPanel(QWidget* parent, Qt::WindowFlags flags)
  : Superclass(parent, flags)
{
  this->constructor();
}

//-----------------------------------------------------------------------------
pqDualVisibilityPanel::~pqDualVisibilityPanel()
{
  this->releaseHistogramSource();
}

//-----------------------------------------------------------------------------
void pqDualVisibilityPanel::constructor()
{
  this->setWindowTitle(tr("Dual Visibility"));
  this->setObjectName("DualVisibilityPanel");
  this->RepresentationConnection = vtkSmartPointer<vtkEventQtSlotConnect>::New();

  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  this->Status = new QLabel(body);
  this->Status->setObjectName("Status");
  this->Status->setWordWrap(true);
  layout->addWidget(this->Status);

  this->LogScale = new QCheckBox(tr("Log scale histograms"), body);
  this->LogScale->setObjectName("LogScale");
  this->LogScale->setToolTip(tr("Bars of log10(1 + visibility) instead of visibility"));
  layout->addWidget(this->LogScale);
  QObject::connect(this->LogScale, &QCheckBox::toggled, this, &pqDualVisibilityPanel::updateBars);

  for (int m = 0; m < 2; ++m)
  {
    Editor& e = this->Editors[m];
    e.Name = DefaultName[m];
    e.Group = new QGroupBox(QString("%1 (%2)").arg(e.Name, Units[m]), body);
    e.Group->setObjectName(QString("%1Group").arg(DefaultName[m]));
    auto* groupLayout = new QVBoxLayout(e.Group);
    e.Widget = new pqTransferFunctionWidget(e.Group);
    e.Widget->setObjectName(QString("%1OpacityEditor").arg(DefaultName[m]));
    e.Widget->setMinimumHeight(140);
    e.Widget->setToolTip(
      tr("Opacity over the visibility histogram: click to add a point, drag to move, "
         "Delete to remove (the same function as in the Color Map Editor)"));
    groupLayout->addWidget(e.Widget, 1);
    e.Total = new QLabel(e.Group);
    e.Total->setObjectName(QString("%1Total").arg(DefaultName[m]));
    groupLayout->addWidget(e.Total);
    QObject::connect(e.Widget, &pqTransferFunctionWidget::controlPointsModified, this,
      [this, m]() { this->commitOpacity(m); });
    if (m == PET)
    {
      auto* row = new QHBoxLayout();
      row->addWidget(new QLabel(tr("Range"), e.Group));
      this->RangeLow = new QDoubleSpinBox(e.Group);
      this->RangeHigh = new QDoubleSpinBox(e.Group);
      this->RangeLow->setObjectName("PETRangeLow");
      this->RangeHigh->setObjectName("PETRangeHigh");
      for (QDoubleSpinBox* box : { this->RangeLow, this->RangeHigh })
      {
        box->setRange(-1e6, 1e6);
        box->setDecimals(2);
        box->setSingleStep(0.5);
        box->setSuffix(" SUV");
        row->addWidget(box);
        QObject::connect(box, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
          &pqDualVisibilityPanel::updateReadouts);
      }
      this->RangeLow->setValue(2.0);
      this->RangeHigh->setValue(8.0);
      this->RangeLow->setToolTip(tr("Lowest bin centre counted"));
      this->RangeHigh->setToolTip(tr("Highest bin centre counted"));
      groupLayout->addLayout(row);
      this->RangeReadout = new QLabel(e.Group);
      this->RangeReadout->setObjectName("PETRangeReadout");
      this->RangeReadout->setWordWrap(true);
      groupLayout->addWidget(this->RangeReadout);
    }
    layout->addWidget(e.Group, 1);
  }

  auto* settings = new QGroupBox(tr("Histograms"), body);
  auto* form = new QFormLayout(settings);
  this->Bins = new QSpinBox(settings);
  this->Bins->setObjectName("NumberOfBins");
  this->Bins->setRange(1, 65536);
  this->Bins->setKeyboardTracking(false);
  this->Bins->setToolTip(tr("The display's NumberOfBins (both modalities)"));
  form->addRow(tr("Number of bins"), this->Bins);
  QObject::connect(this->Bins, QOverload<int>::of(&QSpinBox::valueChanged), this,
    &pqDualVisibilityPanel::setNumberOfBins);
  layout->addWidget(settings);

  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setWidget(body);
  this->setWidget(scroll);

  QObject::connect(&pqActiveObjects::instance(),
    QOverload<pqDataRepresentation*>::of(&pqActiveObjects::representationChanged), this,
    &pqDualVisibilityPanel::setRepresentation);
  this->setRepresentation(pqActiveObjects::instance().activeRepresentation()
      ? qobject_cast<pqDataRepresentation*>(pqActiveObjects::instance().activeRepresentation())
      : nullptr);

  // The GUI test (Testing/GUI): driven from inside the running application.
  if (qEnvironmentVariableIsSet("DUALVISIBILITY_PANEL_TEST"))
  {
    new pqDualVisibilityPanelTest(this, qEnvironmentVariable("DUALVISIBILITY_PANEL_TEST"));
  }
}

//-----------------------------------------------------------------------------
pqDataRepresentation* pqDualVisibilityPanel::representation() const
{
  return this->Editors[PET].OpacityProxy ? this->Representation.data() : nullptr;
}

vtkSMProxy* pqDualVisibilityPanel::opacityFunctionProxy(Modality m) const
{
  return this->Editors[m].OpacityProxy;
}

vtkSMProxy* pqDualVisibilityPanel::colorMapProxy(Modality m) const
{
  return this->Editors[m].ColorProxy;
}

pqTransferFunctionWidget* pqDualVisibilityPanel::editor(Modality m) const
{
  return this->Editors[m].Widget;
}

vtkTable* pqDualVisibilityPanel::histogramTable() const
{
  return this->Table;
}

vtkTable* pqDualVisibilityPanel::barTable(Modality m) const
{
  return this->Editors[m].Bars;
}

double pqDualVisibilityPanel::totalVisibility(Modality m) const
{
  return this->Editors[m].TotalVisibility;
}

double pqDualVisibilityPanel::rangeVisibility() const
{
  return this->RangeVisibility;
}

double pqDualVisibilityPanel::rangeShare() const
{
  return this->RangeShare;
}

void pqDualVisibilityPanel::setPETRange(double low, double high)
{
  this->RangeLow->setValue(low);
  this->RangeHigh->setValue(high);
}

//-----------------------------------------------------------------------------
void pqDualVisibilityPanel::setRepresentation(pqDataRepresentation* repr)
{
  if (repr != this->Representation)
  {
    this->RepresentationConnection->Disconnect();
    this->releaseHistogramSource();
    this->Representation = repr;
    if (repr)
    {
      // The representation type and the transfer-function properties may change later.
      this->RepresentationConnection->Connect(
        repr->getProxy(), vtkCommand::PropertyModifiedEvent, this, SLOT(scheduleRefresh()));
    }
  }
  this->refresh();
}

//-----------------------------------------------------------------------------
void pqDualVisibilityPanel::scheduleRefresh()
{
  if (!this->RefreshPending)
  {
    this->RefreshPending = true;
    QTimer::singleShot(0, this, &pqDualVisibilityPanel::refresh);
  }
}

//-----------------------------------------------------------------------------
void pqDualVisibilityPanel::scheduleHistogramUpdate()
{
  if (!this->UpdatePending)
  {
    this->UpdatePending = true;
    QTimer::singleShot(0, this, &pqDualVisibilityPanel::updateHistograms);
  }
}

//-----------------------------------------------------------------------------
void pqDualVisibilityPanel::refresh()
{
  this->RefreshPending = false;
  pqDataRepresentation* repr = this->Representation;
  vtkSMProxy* proxy = repr ? repr->getProxy() : nullptr;
  const bool dual = IsDualDisplay(proxy) && repr->getView() && repr->getOutputPortFromInput();
  if (!dual)
  {
    for (Editor& e : this->Editors)
    {
      if (e.OpacityProxy || e.ColorProxy)
      {
        e.Widget->initialize(nullptr, false, nullptr, false);
      }
      e.OpacityProxy = nullptr;
      e.ColorProxy = nullptr;
      e.Bars = nullptr;
      e.TotalVisibility = 0.0;
      e.Group->setEnabled(false);
    }
    this->releaseHistogramSource();
    this->setView(nullptr);
    this->Status->setText(
      tr("Select a display shown as <b>Dual Visibility Volume</b> (a CT with its PET)."));
    this->Bins->setEnabled(false);
    this->updateReadouts();
    return;
  }

  for (int m = 0; m < 2; ++m)
  {
    Editor& e = this->Editors[m];
    vtkSMProxy* opacity = vtkSMPropertyHelper(proxy, OpacityProperty[m]).GetAsProxy();
    vtkSMProxy* color = vtkSMPropertyHelper(proxy, ColorProperty[m]).GetAsProxy();
    if (opacity != e.OpacityProxy || color != e.ColorProxy)
    {
      e.OpacityProxy = opacity;
      e.ColorProxy = color;
      auto* pwf =
        opacity ? vtkPiecewiseFunction::SafeDownCast(opacity->GetClientSideObject()) : nullptr;
      auto* stc = color ? vtkScalarsToColors::SafeDownCast(color->GetClientSideObject()) : nullptr;
      e.Widget->initialize(stc, false, pwf, pwf != nullptr);
      e.Widget->setHistogramTable(nullptr);
      e.Bars = nullptr;
    }
    e.Group->setEnabled(opacity != nullptr);
  }
  this->Status->setText(this->Editors[PET].OpacityProxy
      ? tr("<b>%1</b>: CT and PET opacity over their visibility histograms.")
          .arg(repr->getInput()->getSMName())
      : tr("<b>%1</b> has no PET opacity function: choose a PET in its Properties.")
          .arg(repr->getInput()->getSMName()));
  {
    QSignalBlocker block(this->Bins);
    this->Bins->setEnabled(proxy->GetProperty("NumberOfBins") != nullptr);
    if (proxy->GetProperty("NumberOfBins"))
    {
      this->Bins->setValue(vtkSMPropertyHelper(proxy, "NumberOfBins").GetAsInt());
    }
  }

  // The private histogram source: the display's CT in the display's view.
  pqView* view = repr->getView();
  pqOutputPort* port = repr->getOutputPortFromInput();
  vtkSMProxy* source = this->HistogramSource;
  if (!source || vtkSMPropertyHelper(source, "Input").GetAsProxy() != port->getSourceProxy() ||
    static_cast<int>(vtkSMPropertyHelper(source, "Input").GetOutputPort()) !=
      port->getPortNumber() ||
    vtkSMPropertyHelper(source, "View").GetAsProxy() != view->getViewProxy())
  {
    this->releaseHistogramSource();
    vtkSMSessionProxyManager* pxm = proxy->GetSessionProxyManager();
    this->HistogramSource.TakeReference(
      vtkSMSourceProxy::SafeDownCast(pxm->NewProxy("filters", "VisibilityHistograms")));
    this->Reducer.TakeReference(
      vtkSMSourceProxy::SafeDownCast(pxm->NewProxy("filters", "ReductionFilter")));
    this->Fetcher.TakeReference(
      vtkSMSourceProxy::SafeDownCast(pxm->NewProxy("filters", "ClientServerMoveData")));
    if (!this->HistogramSource || !this->Reducer || !this->Fetcher)
    {
      this->releaseHistogramSource();
      this->Status->setText(tr("The DualVisibility plugin's Visibility Histograms source is "
                               "missing: load the plugin on the server too."));
      return;
    }
    vtkSMPropertyHelper(this->HistogramSource, "Input")
      .Set(port->getSourceProxy(), port->getPortNumber());
    vtkSMPropertyHelper(this->HistogramSource, "View").Set(view->getViewProxy());
    this->HistogramSource->UpdateVTKObjects();
    vtkSMPropertyHelper(this->Reducer, "Input").Set(this->HistogramSource);
    this->Reducer->UpdateVTKObjects();
    vtkSMPropertyHelper(this->Fetcher, "Input").Set(this->Reducer);
    vtkSMPropertyHelper(this->Fetcher, "OutputDataType").Set(VTK_TABLE);
    this->Fetcher->UpdateVTKObjects();
  }
  this->setView(view);
  this->scheduleHistogramUpdate();
}

//-----------------------------------------------------------------------------
void pqDualVisibilityPanel::setView(pqView* view)
{
  if (view == this->View)
  {
    return;
  }
  if (this->View)
  {
    QObject::disconnect(this->View, nullptr, this, nullptr);
  }
  this->View = view;
  if (view)
  {
    QObject::connect(
      view, &pqView::endRender, this, &pqDualVisibilityPanel::scheduleHistogramUpdate);
  }
}

//-----------------------------------------------------------------------------
void pqDualVisibilityPanel::releaseHistogramSource()
{
  // Consumers first, so that no proxy outlives its input's reference to it.
  this->Fetcher = nullptr;
  this->Reducer = nullptr;
  this->HistogramSource = nullptr;
}

//-----------------------------------------------------------------------------
void pqDualVisibilityPanel::updateHistograms()
{
  this->UpdatePending = false;
  if (!this->HistogramSource || !this->Fetcher)
  {
    return;
  }
  // The source's table changes with every render of the display, not with its properties.
  this->HistogramSource->MarkModified(this->HistogramSource);
  this->Reducer->UpdatePipeline();
  this->Fetcher->UpdatePipeline();
  auto* fetcher = vtkAlgorithm::SafeDownCast(this->Fetcher->GetClientSideObject());
  vtkTable* fetched = fetcher ? vtkTable::SafeDownCast(fetcher->GetOutputDataObject(0)) : nullptr;
  this->Table = vtkSmartPointer<vtkTable>::New();
  if (fetched)
  {
    this->Table->DeepCopy(fetched);
  }
  ++this->Updates;

  // Modality names: the columns "<name> value", in the table's order (CT, then PET).
  int found = 0;
  for (vtkIdType c = 0; c < this->Table->GetNumberOfColumns() && found < 2; ++c)
  {
    const QString name = this->Table->GetColumnName(c);
    if (name.endsWith(" value"))
    {
      this->Editors[found++].Name = name.left(name.size() - 6);
    }
  }
  for (int m = 0; m < 2; ++m)
  {
    Editor& e = this->Editors[m];
    vtkDataArray* visibility = Column(this->Table, e.Name + " visibility");
    double total = 0.0;
    vtkDataArray* stored = vtkDataArray::SafeDownCast(this->Table->GetFieldData()->GetAbstractArray(
      (e.Name + " total visibility").toUtf8().data()));
    if (stored && stored->GetNumberOfTuples() > 0)
    {
      total = stored->GetComponent(0, 0);
    }
    else if (visibility)
    {
      for (vtkIdType r = 0; r < visibility->GetNumberOfTuples(); ++r)
      {
        total += visibility->GetComponent(r, 0);
      }
    }
    e.TotalVisibility = total;
    e.Group->setTitle(QString("%1 (%2)").arg(e.Name, Units[m]));
  }
  this->updateBars();
  this->updateReadouts();
}

//-----------------------------------------------------------------------------
void pqDualVisibilityPanel::updateBars()
{
  const bool log = this->LogScale->isChecked();
  for (Editor& e : this->Editors)
  {
    vtkDataArray* values = Column(this->Table, e.Name + " value");
    vtkDataArray* visibility = Column(this->Table, e.Name + " visibility");
    e.Bars = nullptr;
    if (e.OpacityProxy && values && visibility && values->GetNumberOfTuples() > 0)
    {
      // vtkScalarsToColorsItem's bars: column 0 the bin centres, column 1 the heights
      // (scaled to the highest bar).
      vtkNew<vtkDoubleArray> x, y;
      x->SetName((e.Name + " value").toUtf8().data());
      y->SetName((e.Name + " visibility").toUtf8().data());
      double highest = 0.0;
      for (vtkIdType r = 0; r < values->GetNumberOfTuples(); ++r)
      {
        const double v = std::max(0.0, visibility->GetComponent(r, 0));
        const double h = log ? std::log10(1.0 + v) : v;
        x->InsertNextValue(values->GetComponent(r, 0));
        y->InsertNextValue(h);
        highest = std::max(highest, h);
      }
      if (highest > 0.0)
      {
        e.Bars = vtkSmartPointer<vtkTable>::New();
        e.Bars->AddColumn(x);
        e.Bars->AddColumn(y);
      }
    }
    if (e.OpacityProxy)
    {
      e.Widget->setHistogramTable(e.Bars);
    }
  }
}

//-----------------------------------------------------------------------------
void pqDualVisibilityPanel::updateReadouts()
{
  if (!this->RangeReadout)
  {
    return; // still being built
  }
  const bool valid = this->Table && this->Table->GetNumberOfRows() > 0;
  QString reason;
  if (this->Table && !valid)
  {
    vtkAbstractArray* why = this->Table->GetFieldData()->GetAbstractArray("InvalidReason");
    reason = why && why->GetNumberOfValues() > 0
      ? QString::fromStdString(why->GetVariantValue(0).ToString())
      : tr("no histograms yet");
  }
  for (Editor& e : this->Editors)
  {
    e.Total->setText(!e.OpacityProxy ? QString()
        : valid
        ? tr("Total visibility: %1").arg(Number(e.TotalVisibility))
        : tr("Histograms invalid: %1").arg(reason.isEmpty() ? tr("not rendered yet") : reason));
  }

  const Editor& pet = this->Editors[PET];
  const double low = this->RangeLow->value();
  const double high = this->RangeHigh->value();
  this->RangeVisibility = 0.0;
  this->RangeShare = 0.0;
  vtkDataArray* values = Column(this->Table, pet.Name + " value");
  vtkDataArray* visibility = Column(this->Table, pet.Name + " visibility");
  if (!pet.OpacityProxy || !values || !visibility)
  {
    this->RangeReadout->setText(QString());
    return;
  }
  for (vtkIdType r = 0; r < values->GetNumberOfTuples(); ++r)
  {
    const double x = values->GetComponent(r, 0);
    if (low <= x && x <= high)
    {
      this->RangeVisibility += visibility->GetComponent(r, 0);
    }
  }
  this->RangeShare = pet.TotalVisibility > 0.0 ? this->RangeVisibility / pet.TotalVisibility : 0.0;
  this->RangeReadout->setText(
    tr("%1 %2 to %3 %4: visibility %5, %6 % of the %1 total")
      .arg(pet.Name, Number(low), Number(high), Units[PET], Number(this->RangeVisibility),
        QString::number(100.0 * this->RangeShare, 'f', 2)));
}

//-----------------------------------------------------------------------------
void pqDualVisibilityPanel::commitOpacity(int modality)
{
  Editor& e = this->Editors[modality];
  vtkPiecewiseFunction* pwf = e.Widget->piecewiseFunction();
  if (!e.OpacityProxy || !pwf || !e.OpacityProxy->GetProperty("Points"))
  {
    return;
  }
  // The editor changed the proxy's client-side function: its Points property follows, in an
  // undo set (as the Color Map Editor does), and the views render.
  std::vector<double> points(4 * static_cast<std::size_t>(pwf->GetSize()));
  for (int i = 0; i < pwf->GetSize(); ++i)
  {
    pwf->GetNodeValue(i, &points[4 * i]);
  }
  BEGIN_UNDO_SET(tr("Edit %1 opacity").arg(e.Name));
  vtkSMPropertyHelper(e.OpacityProxy, "Points")
    .Set(points.data(), static_cast<unsigned int>(points.size()));
  e.OpacityProxy->UpdateVTKObjects();
  END_UNDO_SET();
  pqApplicationCore::instance()->render();
}

//-----------------------------------------------------------------------------
void pqDualVisibilityPanel::setNumberOfBins()
{
  vtkSMProxy* proxy = this->Representation ? this->Representation->getProxy() : nullptr;
  if (!proxy || !proxy->GetProperty("NumberOfBins") ||
    vtkSMPropertyHelper(proxy, "NumberOfBins").GetAsInt() == this->Bins->value())
  {
    return;
  }
  BEGIN_UNDO_SET(tr("Number of visibility histogram bins"));
  vtkSMPropertyHelper(proxy, "NumberOfBins").Set(this->Bins->value());
  proxy->UpdateVTKObjects();
  END_UNDO_SET();
  if (this->View)
  {
    this->View->render();
  }
}
