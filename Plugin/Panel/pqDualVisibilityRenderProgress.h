// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   pqDualVisibilityRenderProgress
 * @brief   ParaView's progress bar during a still render of a view that shows a
 *          "Dual Visibility Volume" display
 *
 * Ray casting CT and PET with both histograms can take seconds per still render on a software
 * OpenGL or a large study, and ParaView shows no progress for renders. This auto-start object
 * watches every render view: when a still render begins (vtkSMViewProxy's StartEvent, before
 * any OpenGL work) in a view with a visible Dual Visibility display, the status bar's progress
 * bar reads "Dual Visibility: rendering CT and PET" until the render ends. Interactive renders
 * (a camera being dragged) show nothing: they are meant to be quick, and a bar flashing at
 * every frame would only distract. The message is posted before the render, not from inside
 * it: a Qt repaint in the middle of VTK's OpenGL work would take its context.
 */
#ifndef pqDualVisibilityRenderProgress_h
#define pqDualVisibilityRenderProgress_h

#include <QObject>

#include <vtkSmartPointer.h>

class pqView;
class vtkEventQtSlotConnect;
class vtkObject;

class pqDualVisibilityRenderProgress : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  pqDualVisibilityRenderProgress(QObject* parent = nullptr);
  ~pqDualVisibilityRenderProgress() override;

  /// ParaView's auto-start interface.
  void startup();
  void shutdown();

  /// The text the progress bar shows during such a render.
  static QString message();
  /// How many still renders showed it since startup.
  int shownRenders() const { return this->Shown; }

private Q_SLOTS:
  void watch(pqView* view);
  void renderBegins(vtkObject* view, unsigned long, void*, void* callData);
  void renderEnds(vtkObject* view, unsigned long, void*, void* callData);

private:
  Q_DISABLE_COPY(pqDualVisibilityRenderProgress)
  /// Whether @a view (a view proxy) shows a visible Dual Visibility Volume display.
  static bool ShowsDualVisibility(vtkObject* view);

  vtkSmartPointer<vtkEventQtSlotConnect> Connections;
  bool Showing = false; // a render shows the progress bar now
  int Shown = 0;
};

#endif
