/**
 * @class   vtkIntensityFeatures
 * @brief   The paper's intensity-based baseline features ("Intensity Features").
 *
 * Computes from one scalar point array (IntensityArrayName, default "Intensity") the features the
 * paper compares its CSC features with (Sec. 5.2), marked with vtkSparseVRKeys::FEATURE_ARRAY
 * so the Forest Classifier uses them by default:
 * - Method TZENG11 (Tzeng et al., used with a random forest by Soundararajan & Schultz):
 *   Tzeng11_Intensity, Tzeng11_GradientMagnitude, Tzeng11_NeighborXMinus, ..._NeighborXPlus,
 *   ..._NeighborYMinus, ..._NeighborYPlus, ..._NeighborZMinus, ..._NeighborZPlus (face
 *   neighbours; at the volume's border the missing neighbour is the voxel itself), and
 *   Position_X, Position_Y, Position_Z (voxel index normalised to [0, 1] over the whole
 *   extent, the names the CSC filter uses): 11 features;
 * - Method KNISS3 (the axes of Kniss et al.'s 3D transfer function): Kniss3_Intensity,
 *   Kniss3_GradientMagnitude and Kniss3_SecondDerivative (along the gradient, g^T H g / |g|^2;
 *   0 where the gradient vanishes).
 * Derivatives are in world units (the spacing), central inside and second-order one-sided at
 * the borders. All outputs are float. The filter works on pieces and requested extents (it asks
 * for two ghost layers), so on N MPI ranks each computes its piece and the result equals one
 * rank's, and an Extract Subset of one slice computes that slice (field data
 * IntensityFeaturesComputedVoxels and IntensityFeaturesReadVoxels count what it computed and read).
 */

#ifndef vtkIntensityFeatures_h
#define vtkIntensityFeatures_h

#include "SparseVRFiltersModule.h"
#include "vtkImageAlgorithm.h"

#include <string>

class vtkImageData;

class SPARSEVRFILTERS_EXPORT vtkIntensityFeatures : public vtkImageAlgorithm
{
public:
  static vtkIntensityFeatures* New();
  vtkTypeMacro(vtkIntensityFeatures, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    TZENG11 = 0,
    KNISS3 = 1
  };

  ///@{
  /// Name of the scalar point array the features are computed from. Default "Intensity".
  vtkSetStdStringFromCharMacro(IntensityArrayName);
  vtkGetCharFromStdStringMacro(IntensityArrayName);
  ///@}

  ///@{
  /// TZENG11 (11 features, default) or KNISS3 (3 features).
  vtkSetMacro(Method, int);
  vtkGetMacro(Method, int);
  ///@}

protected:
  vtkIntensityFeatures() = default;
  ~vtkIntensityFeatures() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // Empty when the input can be processed here; else what is wrong.
  // `alone`: one process (no rank to get missing ghost layers from).
  std::string CheckInput(vtkImageData* input, vtkInformation* inInfo, vtkInformation* outInfo, bool alone);

  int Method = TZENG11;
  std::string IntensityArrayName = "Intensity";

private:
  vtkIntensityFeatures(const vtkIntensityFeatures&) = delete;
  void operator=(const vtkIntensityFeatures&) = delete;
};

#endif
