/**
 * @class   vtkProbabilisticVolumeRepresentation
 * @brief   "Probabilistic Volume": volume rendering of class probabilities with one 1D transfer
 *          function per class (paper, section 4.5).
 *
 * An image volume representation whose mapper does not render a scalar array through one
 * transfer function, but the RGBA that vtkProbabilisticVolumeCompositor composes from the
 * Probability_<class> point arrays with each class's lookup table and opacity function
 * (Eq. 8-9); the GPU ray caster then composites it front to back (Eq. 6-7), with optional
 * shading. The composition runs at render time, in the rendering pipeline: the compositor's
 * modification time includes every class's lookup table and opacity function, so an edit of a
 * transfer function, of the data or of an option recomposes on the next render, on every process
 * that holds data (the data stays on the server in client-server mode).
 *
 * Per class, the lookup table is ParaView's own lookup table of that class's probability array
 * (set by the server-manager proxy vtkSMProbabilisticVolumeRepresentationProxy through
 * AddClassLookupTable / AddClassLookupTableArray, paired by index), so users edit it in the Color
 * Map Editor and it is saved in state files. A class without one gets the paper's defaults.
 *
 * Differences from the Volume representation: the colouring array selects nothing here (it only
 * chooses which class's transfer function the Color Map Editor shows); the mapper is always the
 * GPU ray caster (VolumeRenderingMode is ignored); separate opacity arrays and 2D transfer
 * functions do not apply.
 */

#ifndef vtkProbabilisticVolumeRepresentation_h
#define vtkProbabilisticVolumeRepresentation_h

#include "SparseVRRepresentationsModule.h"
#include "vtkImageVolumeRepresentation.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkPiecewiseFunction;
class vtkProbabilisticVolumeCompositor;
class vtkScalarsToColors;
class vtkStringArray;
class vtkVolumeProperty;

class SPARSEVRREPRESENTATIONS_EXPORT vtkProbabilisticVolumeRepresentation
  : public vtkImageVolumeRepresentation
{
public:
  static vtkProbabilisticVolumeRepresentation* New();
  vtkTypeMacro(vtkProbabilisticVolumeRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

  ///@{
  /// The classes to compose (names of Probability_<class> point arrays); a class left out
  /// contributes neither colour nor opacity. None: nothing is shown.
  void AddProbabilityArray(const char* name);
  void ClearProbabilityArrays();
  ///@}

  ///@{
  /// Per-class transfer functions: the i-th lookup table belongs to the i-th array name.
  void AddClassLookupTable(vtkScalarsToColors* lut);
  void RemoveAllClassLookupTables();
  void AddClassLookupTableArray(const char* arrayName);
  void ClearClassLookupTableArrays();
  ///@}

  ///@{
  /// See vtkProbabilisticVolumeCompositor.
  void SetUncertaintyDisplay(int mode);
  void SetUncertaintyStrength(double strength);
  void SetUncertaintyArrayName(const char* name);
  void SetOpacityWeightedColor(bool weighted);
  ///@}

  /// Scales the composed opacity (the Styling > Opacity of the display, shared with the surface
  /// representations): 1 renders Eq. 9 as it is, 0.5 every voxel half as opaque. Default 1.
  void SetOpacity(double opacity);

  /**
   * The classes of the last input on this process, in label order, as 6 strings per class
   * (array name, class name, default red, green, blue, default max opacity). The proxy gathers
   * them from the data server (vtkPVProbabilityClassInformation) to create the per-class lookup
   * tables with the paper's defaults.
   */
  vtkStringArray* GetClassDefaults();

  vtkProbabilisticVolumeCompositor* GetCompositor();

protected:
  vtkProbabilisticVolumeRepresentation();
  ~vtkProbabilisticVolumeRepresentation() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  void UpdateMapperParameters() override;

private:
  vtkProbabilisticVolumeRepresentation(const vtkProbabilisticVolumeRepresentation&) = delete;
  void operator=(const vtkProbabilisticVolumeRepresentation&) = delete;

  void PassLookupTablesToCompositor();

  vtkNew<vtkProbabilisticVolumeCompositor> Compositor;
  // The volume property the actor renders with: the lighting of this->Property, but alpha
  // straight from the composed 4th component (a ramp 0 -> 0, 255 -> 1).
  vtkNew<vtkVolumeProperty> CompositeProperty;
  vtkNew<vtkPiecewiseFunction> AlphaRamp;
  vtkNew<vtkStringArray> ClassDefaults;
  std::vector<vtkSmartPointer<vtkScalarsToColors>> ClassLookupTables;
  std::vector<std::string> ClassLookupTableArrays;
  bool LookupTablesChanged = false;
};

#endif
