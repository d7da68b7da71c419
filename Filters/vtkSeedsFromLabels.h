/**
 * @class   vtkSeedsFromLabels
 * @brief   Simulates a user's scribbles from a label volume ("Seeds From Labels").
 *
 * Picks NumberOfSlices slices normal to SliceAxis on which every class appears (spread evenly
 * over them), takes each class's interior on those slices eroded by ErosionRadius voxels, and
 * keeps a random Fraction of it, at most MaxSeedsPerClassAndSlice voxels per class and slice.
 * This is the paper's "voxel selection (N slices)". Output: the input with an added integer
 * point array (SeedArrayName, default "Seeds"; 0 = not labeled, 1..L = classes) and field data
 * "SeedSlices" (the chosen slice indices) and "SeedsPerClass". The label array is the point array
 * named LabelArrayName (default "TrueLabel"); labels <= 0 are never seeded.
 *
 * On N MPI ranks each rank outputs its piece of the one seed volume a single process makes: the
 * slices and the random thinning are chosen over the whole volume (the filter asks for
 * ErosionRadius ghost layers and gathers each chosen slice's candidates from all ranks).
 */

#ifndef vtkSeedsFromLabels_h
#define vtkSeedsFromLabels_h

#include "SparseVRFiltersModule.h"
#include "vtkImageAlgorithm.h"

#include <string>

class SPARSEVRFILTERS_EXPORT vtkSeedsFromLabels : public vtkImageAlgorithm
{
public:
  static vtkSeedsFromLabels* New();
  vtkTypeMacro(vtkSeedsFromLabels, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Axis the slices are normal to: 0 = x, 1 = y, 2 = z (default).
  vtkSetMacro(SliceAxis, int);
  vtkGetMacro(SliceAxis, int);
  ///@}

  ///@{
  /// Number of slices that receive seeds. Default 3.
  vtkSetMacro(NumberOfSlices, int);
  vtkGetMacro(NumberOfSlices, int);
  ///@}

  ///@{
  /// Seeds lie at least this many voxels inside their class (a class too thin for it keeps its
  /// deepest voxels). Default 2.
  vtkSetMacro(ErosionRadius, int);
  vtkGetMacro(ErosionRadius, int);
  ///@}

  ///@{
  /// Fraction of each class's eroded interior on a slice that is kept, in (0, 1]. Default 1.
  vtkSetMacro(Fraction, double);
  vtkGetMacro(Fraction, double);
  ///@}

  ///@{
  /// Upper bound on seeds per class and slice; 0 = no bound. Default 300.
  vtkSetMacro(MaxSeedsPerClassAndSlice, int);
  vtkGetMacro(MaxSeedsPerClassAndSlice, int);
  ///@}

  ///@{
  /// Seed of the random thinning. Default 0.
  vtkSetMacro(RandomSeed, int);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /// Point array holding the classes to draw seeds from. Default "TrueLabel".
  vtkSetStdStringFromCharMacro(LabelArrayName);
  vtkGetCharFromStdStringMacro(LabelArrayName);
  ///@}

  ///@{
  /// Name of the output seed array. Default "Seeds".
  vtkSetStdStringFromCharMacro(SeedArrayName);
  vtkGetCharFromStdStringMacro(SeedArrayName);
  ///@}

protected:
  vtkSeedsFromLabels() = default;
  ~vtkSeedsFromLabels() override = default;

  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  // Empty when the properties can work; else what is wrong with which.
  std::string CheckParameters() const;

  int SliceAxis = 2;
  int NumberOfSlices = 3;
  int ErosionRadius = 2;
  double Fraction = 1.0;
  int MaxSeedsPerClassAndSlice = 300;
  int RandomSeed = 0;
  std::string LabelArrayName = "TrueLabel";
  std::string SeedArrayName = "Seeds";

private:
  vtkSeedsFromLabels(const vtkSeedsFromLabels&) = delete;
  void operator=(const vtkSeedsFromLabels&) = delete;
};

#endif
