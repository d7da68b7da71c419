/**
 * @class   vtkSyntheticSceneSource
 * @brief   Deterministic test volumes with ground truth ("Synthetic Scene" in ParaView).
 *
 * Produces a vtkImageData with the point arrays "Intensity" (float, active scalars; background
 * 0, structures 1, plus Gaussian noise of standard deviation NoiseLevel) and "TrueLabel" (int,
 * classes 1..L with 1 = background), and a field-data string array "LabelNames" naming the
 * classes. Scenes follow the paper's experiments and failure cases; see
 * sparsevr::scenes::SceneKind. The same Scene, Dimensions, NoiseLevel and RandomSeed always
 * give the same volume, and any sub-extent can be produced on its own (pieces for MPI ranks
 * match the serial volume exactly).
 */

#ifndef vtkSyntheticSceneSource_h
#define vtkSyntheticSceneSource_h

#include "SparseVRFiltersModule.h"
#include "vtkImageAlgorithm.h"

class SPARSEVRFILTERS_EXPORT vtkSyntheticSceneSource : public vtkImageAlgorithm
{
public:
  static vtkSyntheticSceneSource* New();
  vtkTypeMacro(vtkSyntheticSceneSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SceneTypes
  {
    NOISY_SPIRAL = 0,
    ALPHABET = 1,
    OVERLAPPING_ALPHABET = 2,
    TUBES = 3,
    BALLS_AND_RODS = 4,
    TEXTURES = 5,
    SHELLS = 6,
    HELIX = 7
  };

  ///@{
  /// Which scene (SceneTypes). Default NOISY_SPIRAL.
  vtkSetMacro(Scene, int);
  vtkGetMacro(Scene, int);
  ///@}

  ///@{
  /// Number of voxels along x, y, z (each 1..4096). Default 64^3.
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  ///@{
  /// Standard deviation of the additive Gaussian noise relative to the contrast (structures are
  /// 1 above the background). Default 0.25.
  vtkSetMacro(NoiseLevel, double);
  vtkGetMacro(NoiseLevel, double);
  ///@}

  ///@{
  /// Seed of the noise and of random placements (BallsAndRods). Default 0.
  vtkSetMacro(RandomSeed, int);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /// Voxel spacing of the output. Default 1 1 1.
  vtkSetVector3Macro(Spacing, double);
  vtkGetVector3Macro(Spacing, double);
  ///@}

protected:
  vtkSyntheticSceneSource();
  ~vtkSyntheticSceneSource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Scene = NOISY_SPIRAL;
  int Dimensions[3] = { 64, 64, 64 };
  double NoiseLevel = 0.25;
  int RandomSeed = 0;
  double Spacing[3] = { 1.0, 1.0, 1.0 };

private:
  vtkSyntheticSceneSource(const vtkSyntheticSceneSource&) = delete;
  void operator=(const vtkSyntheticSceneSource&) = delete;
};

#endif
