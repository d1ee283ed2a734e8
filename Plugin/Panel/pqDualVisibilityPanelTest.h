// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   pqDualVisibilityPanelTest
 * @brief   the panel's GUI test, run inside the real `paraview` application
 *
 * Made by pqDualVisibilityPanel when the environment variable DUALVISIBILITY_PANEL_TEST names
 * an output folder (Testing/GUI/test_panel_gui.py sets it and opens a state file). Once a
 * display shown as "Dual Visibility Volume" exists it makes that display active, shows the
 * panel and, through the panel's own widgets: moves a PET opacity control point in the
 * panel's pqTransferFunctionWidget, picks a PET range in the spin boxes, undoes and redoes the
 * edit. It checks the proxies, the histogram bars, the render and the readouts, writes
 * `panel_test.log` (one line per check, "ok" or "FAILED") and screenshots of the panel and
 * of the main window into the folder, then quits ParaView with 0 (all passed) or 1.
 */
#ifndef pqDualVisibilityPanelTest_h
#define pqDualVisibilityPanelTest_h

#include <QObject>
#include <QPointer>
#include <QString>
#include <QStringList>

#include <functional>

class pqDualVisibilityPanel;

class pqDualVisibilityPanelTest : public QObject
{
  Q_OBJECT

public:
  pqDualVisibilityPanelTest(pqDualVisibilityPanel* panel, const QString& outputDirectory);

private Q_SLOTS:
  void poll();

private:
  void run();
  bool check(bool condition, const QString& what);
  bool waitFor(const std::function<bool()>& condition, int milliseconds);
  void finish();

  QPointer<pqDualVisibilityPanel> Panel;
  QString Output;
  QStringList Log;
  int Failures = 0;
  int Polls = 0;
  bool StateLoaded = false;
};

#endif
