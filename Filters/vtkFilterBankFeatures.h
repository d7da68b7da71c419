/**
 * @class   vtkFilterBankFeatures
 * @brief   The standard multi-scale filter bank of pixel classification ("Filter Bank Features").
 *
 * Computes from one scalar point array (Scalars, default the active point scalars) ilastik's feature
 * families at every scale of Scales (Gaussian standard deviations, default 0.7 1 1.6 3.5 5):
 * Gaussian smoothing, Laplacian of Gaussian, Gaussian gradient magnitude, difference of
 * Gaussians G(s) - G(0.66 s), the three structure-tensor eigenvalues (gradients at s, products
 * smoothed at 2 s) and the three Hessian eigenvalues, as float point arrays FB_<family>_<sigma>
 * and FB_<family>_<sigma>_<k> (k = 0 the smallest eigenvalue), each marked as a SparseVR
 * feature for the Forest Classifier: 10 per scale, 50 with the defaults. The definitions are the
 * reference pipeline's (scipy.ndimage, mirrored borders); the README says where ilastik's differ.
 * Each family can be turned off. Scales are in voxels on every axis (ScaleUnits VOXELS, as ilastik
 * and scipy) or in units of the smallest spacing (SMALLEST_SPACING). The output is the input with
 * all its arrays plus the features; field data FilterBankSeconds. Works on pieces and requested
 * extents: it asks for the ghost layers its kernels need and computes only the requested extent
 * (field data FilterBankComputedVoxels and FilterBankReadVoxels count what it computed and read).
 */

#ifndef vtkFilterBankFeatures_h
#define vtkFilterBankFeatures_h

#include "SparseVRFiltersModule.h"
#include "vtkImageAlgorithm.h"

#include <string>
#include <vector>

class SPARSEVRFILTERS_EXPORT vtkFilterBankFeatures : public vtkImageAlgorithm
{
public:
  static vtkFilterBankFeatures* New();
  vtkTypeMacro(vtkFilterBankFeatures, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ScaleUnitsType
  {
    VOXELS = 0,
    SMALLEST_SPACING = 1
  };

  ///@{
  /// The one-component point array to filter; empty (default) = the active point scalars. A
  /// named array that does not fit is an error, never replaced by another.
  vtkSetStdStringFromCharMacro(ScalarsName);
  vtkGetCharFromStdStringMacro(ScalarsName);
  ///@}

  ///@{
  /// Scales (Gaussian standard deviations). Default 0.7 1 1.6 3.5 5.
  void AddScale(double sigma);
  void RemoveAllScales();
  void SetScales(const std::vector<double>& scales);
  const std::vector<double>& GetScales() const { return this->Scales; }
  int GetNumberOfScales() const { return static_cast<int>(this->Scales.size()); }
  ///@}

  ///@{
  /// Feature families, all on by default.
  vtkSetMacro(GaussianSmoothing, vtkTypeBool);
  vtkGetMacro(GaussianSmoothing, vtkTypeBool);
  vtkBooleanMacro(GaussianSmoothing, vtkTypeBool);
  vtkSetMacro(LaplacianOfGaussian, vtkTypeBool);
  vtkGetMacro(LaplacianOfGaussian, vtkTypeBool);
  vtkBooleanMacro(LaplacianOfGaussian, vtkTypeBool);
  vtkSetMacro(GradientMagnitude, vtkTypeBool);
  vtkGetMacro(GradientMagnitude, vtkTypeBool);
  vtkBooleanMacro(GradientMagnitude, vtkTypeBool);
  vtkSetMacro(DifferenceOfGaussians, vtkTypeBool);
  vtkGetMacro(DifferenceOfGaussians, vtkTypeBool);
  vtkBooleanMacro(DifferenceOfGaussians, vtkTypeBool);
  vtkSetMacro(StructureTensorEigenvalues, vtkTypeBool);
  vtkGetMacro(StructureTensorEigenvalues, vtkTypeBool);
  vtkBooleanMacro(StructureTensorEigenvalues, vtkTypeBool);
  vtkSetMacro(HessianEigenvalues, vtkTypeBool);
  vtkGetMacro(HessianEigenvalues, vtkTypeBool);
  vtkBooleanMacro(HessianEigenvalues, vtkTypeBool);
  ///@}

  ///@{
  /// VOXELS (default): sigma in voxels on every axis. SMALLEST_SPACING: sigma in units of the
  /// smallest voxel spacing, so an axis with a coarser spacing is smoothed over fewer voxels
  /// (and not at all where that would be under 0.7 voxels), derivatives per smallest spacing.
  vtkSetClampMacro(ScaleUnits, int, VOXELS, SMALLEST_SPACING);
  vtkGetMacro(ScaleUnits, int);
  ///@}

protected:
  vtkFilterBankFeatures();
  ~vtkFilterBankFeatures() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string ScalarsName; // empty: the active point scalars
  std::vector<double> Scales{ 0.7, 1.0, 1.6, 3.5, 5.0 };
  vtkTypeBool GaussianSmoothing = 1;
  vtkTypeBool LaplacianOfGaussian = 1;
  vtkTypeBool GradientMagnitude = 1;
  vtkTypeBool DifferenceOfGaussians = 1;
  vtkTypeBool StructureTensorEigenvalues = 1;
  vtkTypeBool HessianEigenvalues = 1;
  int ScaleUnits = VOXELS;

private:
  vtkFilterBankFeatures(const vtkFilterBankFeatures&) = delete;
  void operator=(const vtkFilterBankFeatures&) = delete;
};

#endif
