/**
 * @class   vtkSMDualVisibilityRepresentationProxy
 * @brief   server-manager proxy of the "Dual Visibility Volume" representation: deleting
 *          the PET source leaves the CT's display in place
 *
 * ParaView's pipeline controller, deleting a source, first deletes every representation that
 * refers to it through a proxy property (vtkSMParaViewPipelineController::
 * UnRegisterDependencies). The PETInput property would make the CT's whole display (every
 * representation type, ROI, clip and transfer-function setting) such a dependent of the PET.
 * The controller takes a source out of the time keeper's "TimeSources" before that, and only
 * when deleting it: this proxy watches that list and empties PETInput when its PET leaves
 * it, so the display stays and draws the CT alone. It also empties PETInput when the PET
 * proxy is unregistered some other way.
 *
 * @sa vtkDualVisibilityVolumeRepresentation
 */
#ifndef vtkSMDualVisibilityRepresentationProxy_h
#define vtkSMDualVisibilityRepresentationProxy_h

#include "DualVisibilityRepresentationModule.h"
#include "vtkSMRepresentationProxy.h"
#include "vtkWeakPointer.h"

#include <vector>

class DUALVISIBILITYREPRESENTATION_EXPORT vtkSMDualVisibilityRepresentationProxy
  : public vtkSMRepresentationProxy
{
public:
  static vtkSMDualVisibilityRepresentationProxy* New();
  vtkTypeMacro(vtkSMDualVisibilityRepresentationProxy, vtkSMRepresentationProxy);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkSMDualVisibilityRepresentationProxy() = default;
  ~vtkSMDualVisibilityRepresentationProxy() override;

  void CreateVTKObjects() override;

  void TimeKeeperModified(vtkObject* caller, unsigned long event, void* data);
  void ProxyUnRegistered(vtkObject* caller, unsigned long event, void* data);
  void DetachPET(vtkSMProxy* pet);
  std::vector<vtkSMProxy*> CurrentTimeSources();

  vtkWeakPointer<vtkSMProxy> TimeKeeper;
  vtkWeakPointer<vtkObject> ProxyManager;
  unsigned long TimeKeeperObserver = 0;
  unsigned long ProxyManagerObserver = 0;
  std::vector<vtkWeakPointer<vtkSMProxy>> TimeSources; // as last seen

private:
  vtkSMDualVisibilityRepresentationProxy(const vtkSMDualVisibilityRepresentationProxy&) = delete;
  void operator=(const vtkSMDualVisibilityRepresentationProxy&) = delete;
};

#endif
