/**
 * @class   vtkSMProbabilisticVolumeRepresentationProxy
 * @brief   Client-side proxy of the "Probabilistic Volume" representation: gives every class its
 *          own ParaView lookup table.
 *
 * Whenever the view updates while the parent representation shows "Probabilistic Volume", this
 * proxy looks for Probability_<class> arrays that have no lookup table yet (in the first update
 * after the user picks the representation, or when a re-classification adds a class), and for
 * each takes ParaView's lookup table of that array (vtkSMTransferFunctionManager: the one the
 * Color Map Editor edits and state files save). A lookup table created here starts with the
 * paper's defaults, which the data server computes (vtkPVProbabilityClassInformation): a
 * constant distinct colour and the opacity ramp TableAlpha(p) = p, transparent for a background
 * class, over the fixed range [0, 1] (never rescaled to the data). A lookup table the user
 * already had for that array is kept as it is. The new class is also added to ProbabilityArrays.
 * If the representation is not coloured by a class array, it is coloured by the first visible
 * class, so the Color Map Editor opens on a class's transfer function.
 *
 * Because this happens on the client in every ParaView application (GUI, pvpython, pvbatch,
 * client-server), no GUI component is needed.
 */

#ifndef vtkSMProbabilisticVolumeRepresentationProxy_h
#define vtkSMProbabilisticVolumeRepresentationProxy_h

#include "SparseVRRepresentationsModule.h"
#include "vtkSMRepresentationProxy.h"
#include "vtkSmartPointer.h" // for the property links

#include <vector>

class vtkSMPropertyLink;

class vtkPVProbabilityClassInformation;

class SPARSEVRREPRESENTATIONS_EXPORT vtkSMProbabilisticVolumeRepresentationProxy
  : public vtkSMRepresentationProxy
{
public:
  static vtkSMProbabilisticVolumeRepresentationProxy* New();
  vtkTypeMacro(vtkSMProbabilisticVolumeRepresentationProxy, vtkSMRepresentationProxy);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The representation type's name in the parent's Representation property.
  static const char* RepresentationTypeName() { return "Probabilistic Volume"; }

  void ViewUpdated(vtkSMProxy* view) override;

  /// Links Shading and OpacityUnitDistance both ways with the parent's Shade and
  /// ScalarOpacityUnitDistance (the Volume representation's, which the GUI hides for this type).
  void CreateVTKObjects() override;

  /**
   * Connects a lookup table to every class array that has none (see the class documentation).
   * Does nothing unless the parent shows this representation. Returns true when it also changed
   * the parent's colouring array (which needs the view to update again).
   */
  bool ConnectClassLookupTables();

  /// Sets every class's lookup table and opacity function back to the paper's defaults.
  void ResetClassLookupTables();

protected:
  vtkSMProbabilisticVolumeRepresentationProxy();
  ~vtkSMProbabilisticVolumeRepresentationProxy() override;

private:
  vtkSMProbabilisticVolumeRepresentationProxy(
    const vtkSMProbabilisticVolumeRepresentationProxy&) = delete;
  void operator=(const vtkSMProbabilisticVolumeRepresentationProxy&) = delete;

  bool IsShown();
  // gathers the classes from the data server and records them in the ClassDefaults property
  bool GatherClasses(vtkPVProbabilityClassInformation* classes);
  static void ApplyDefaults(vtkSMProxy* lut, const double rgb[3], double maxOpacity);

  bool InConnect = false;
  // Shading <-> Shade and OpacityUnitDistance <-> ScalarOpacityUnitDistance
  std::vector<vtkSmartPointer<vtkSMPropertyLink>> SharedPropertyLinks;
};

#endif
