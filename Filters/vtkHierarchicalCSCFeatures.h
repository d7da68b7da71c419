/**
 * @class   vtkHierarchicalCSCFeatures
 * @brief   Hierarchical 3D convolutional sparse coding features ("Hierarchical CSC Features").
 *
 * Learns a dictionary of AtomsPerLevel atoms per level (FilterSizes[m] voxels per axis) from the
 * input volume, codes the volume with it, and passes the level's reconstruction to the next
 * level (paper Sec. 4.3). It codes the point array ScalarsName (default Intensity; empty = the
 * active scalars). Output 0 is the input plus one float point array per level and atom,
 * CSC_L<m>_<kk> (the response map d_k^m * x_k^m; m from 1, kk two digits), and with
 * AppendPosition the voxel index normalised to [0, 1] as Position_X, Position_Y, Position_Z;
 * all are marked as features (vtkSparseVRKeys::FEATURE_ARRAY). Output 1 is the dictionary: a
 * multiblock with one vtkImageData per level ("Level1", ...) whose point arrays Atom_0 ...
 * Atom_{K-1} are the atoms. An optional second input "Dictionary" of that form (or one
 * vtkImageData for one level) is used instead of learning.
 *
 * Field data of output 0, per level m (prefix CSC_L<m>_): LearningObjective,
 * LearningPrimalResidual, LearningDualResidual (sparse coding step of every outer learning
 * iteration), UpdateDataFidelity, UpdatePrimalResidual, UpdateDualResidual (dictionary update
 * step), CodingObjective, CodingPrimalResidual, CodingDualResidual (whole-volume coding),
 * LearningRho, UpdateRho, CodingRho (penalty histories, when Rho is 0 = adaptive),
 * Iterations (learning, coding), Seconds (learning, coding), FinalObjective (objective of the
 * returned codes), LambdaMax, Converged (1 when the tolerance was met), InputScale (mean and
 * standard deviation the level's input was standardised with), LearningGrid and CodingGrid
 * (voxels per axis), LearningCells (sub-volumes in the learning mosaic). CSC_Blocks: the
 * blocks this process coded its piece in (0 = the whole volume at once) and the number of ranks.
 *
 * On N MPI ranks (DistributedCoding Slabs, the default) every level is coded whole, its coding
 * grid split in z-slabs over the ranks (csc/SlabCoding.h): the features are one process's, and
 * each rank holds 1/N of the coder's state. With DistributedCoding Blocks every rank codes its
 * piece with a halo (BlockHalo atom widths of each level, exchanged with the neighbouring ranks
 * between levels) and crops it back. Either way the dictionary is learned once on rank 0 and the
 * statistics that standardise each level are the whole volume's (csc/BlockwiseCoding.h). The same blockwise coding lets one process code a volume whose
 * whole-volume coding does not fit in memory. The dictionary output holds the atoms on rank 0
 * (the other ranks' blocks are empty images), and a Dictionary input is taken from the first
 * rank that has it, so that a dictionary read on rank 0 only serves every rank.
 */

#ifndef vtkHierarchicalCSCFeatures_h
#define vtkHierarchicalCSCFeatures_h

#include "SparseVRFiltersModule.h"
#include "vtkAlgorithm.h"

#include <string>
#include <vector>

class vtkDataObject;
class vtkImageData;
class vtkMultiBlockDataSet;

class SPARSEVRFILTERS_EXPORT vtkHierarchicalCSCFeatures : public vtkAlgorithm
{
public:
  static vtkHierarchicalCSCFeatures* New();
  vtkTypeMacro(vtkHierarchicalCSCFeatures, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Name of the point array to code; empty = the active scalars. Default "Intensity".
  vtkSetStdStringFromCharMacro(ScalarsName);
  vtkGetCharFromStdStringMacro(ScalarsName);
  ///@}

  ///@{
  /// Number of levels of the hierarchy. Default 3.
  vtkSetMacro(Levels, int);
  vtkGetMacro(Levels, int);
  ///@}

  ///@{
  /// Atoms per level. Default 12 (the paper's 24 took twice the time for the same Dice once the
  /// filter bank carries the small-scale features; README, "Default features").
  vtkSetMacro(AtomsPerLevel, int);
  vtkGetMacro(AtomsPerLevel, int);
  ///@}

  ///@{
  /// Atom size (voxels per axis) of every level; one entry per level. Default 7 15 31.
  void SetNumberOfFilterSizes(int n);
  int GetNumberOfFilterSizes() const { return static_cast<int>(this->FilterSizes.size()); }
  void SetFilterSize(int level, int size);
  int GetFilterSize(int level) const;
  void AddFilterSize(int size);
  void RemoveAllFilterSizes();
  ///@}

  ///@{
  /// Weight of the l1 sparsity term. Default 1.
  vtkSetMacro(Lambda, double);
  vtkGetMacro(Lambda, double);
  ///@}

  ///@{
  /// ADMM penalty: 0 = adaptive (residual balancing from 5 Lambda^0.7), > 0 fixed. Default 0.
  vtkSetMacro(Rho, double);
  vtkGetMacro(Rho, double);
  ///@}

  ///@{
  /// ADMM over-relaxation in (0, 2). Default 1.8.
  vtkSetMacro(Relaxation, double);
  vtkGetMacro(Relaxation, double);
  ///@}

  ///@{
  /// Outer dictionary learning iterations per level. Default 20.
  vtkSetMacro(LearningIterations, int);
  vtkGetMacro(LearningIterations, int);
  ///@}

  ///@{
  /// Maximum whole-volume coding iterations per level. Default 20.
  vtkSetMacro(CodingIterations, int);
  vtkGetMacro(CodingIterations, int);
  ///@}

  ///@{
  /// Coding stops when both normalised ADMM residuals are below this. Default 0.01.
  vtkSetMacro(Tolerance, double);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /// Fraction of sparse maps dropped from every dictionary update (blackout). Default 0.125.
  vtkSetMacro(BlackoutFraction, double);
  vtkGetMacro(BlackoutFraction, double);
  ///@}

  enum BoundaryMode
  {
    CIRCULAR = 0,
    PADDED = 1
  };
  ///@{
  /// Boundary: CIRCULAR (periodic, default) or PADDED (mirror-padded, cropped back).
  vtkSetMacro(Boundary, int);
  vtkGetMacro(Boundary, int);
  ///@}

  enum LevelResolutions
  {
    FULL = 0,
    PYRAMID = 1
  };
  ///@{
  /// LevelResolution: FULL codes every level on the volume's grid (the paper's); PYRAMID codes
  /// level m on its input reduced by 2^(m-1) with atoms of FilterSizes[m] / 2^(m-1) voxels and
  /// interpolates its responses back (csc/HierarchicalCSC.h). Pyramid codes whole volumes, blocks and
  /// slabs (csc/BlockwiseCoding.h).
  vtkSetMacro(LevelResolution, int);
  vtkGetMacro(LevelResolution, int);
  ///@}

  enum InitialAtomsModes
  {
    RANDOM = 0,
    PATCHES = 1
  };
  ///@{
  /// Where learning starts: RANDOM, atoms of i.i.d. normal values (the paper's), or PATCHES
  /// (default), patches of the level's input around the peaks of its local energy, so that the
  /// dictionary depends less on RandomSeed.
  vtkSetMacro(InitialAtoms, int);
  vtkGetMacro(InitialAtoms, int);
  ///@}

  enum ResponseForms
  {
    RAW = 0,
    POOLED = 1,
    RAW_AND_POOLED = 2
  };
  ///@{
  /// Which feature arrays each atom gives: RAW, the response map d_k * x_k (CSC_L<m>_<kk>, the
  /// paper's); POOLED, |d_k * x_k| smoothed by a Gaussian of a quarter of the atom's size
  /// (CSC_L<m>_<kk>_Pooled); or RAW_AND_POOLED, both (default).
  vtkSetMacro(Responses, int);
  vtkGetMacro(Responses, int);
  ///@}

  ///@{
  /// Standardise every level's input to zero mean and unit variance. Default on.
  vtkSetMacro(Normalize, bool);
  vtkGetMacro(Normalize, bool);
  vtkBooleanMacro(Normalize, bool);
  ///@}

  ///@{
  /// Level m+1 codes the approximation of level m (the paper's hierarchy). Off: every level
  /// codes the volume itself with its own atom size (the multi-scale ablation). Default on.
  vtkSetMacro(Hierarchical, bool);
  vtkGetMacro(Hierarchical, bool);
  vtkBooleanMacro(Hierarchical, bool);
  ///@}

  enum AutoModes
  {
    AUTO_OFF = 0,
    AUTO_MODEL_SIZE = 1,
    AUTO_CHEAPEST_MODELS = 2
  };
  ///@{
  /// Auto: AUTO_OFF (default) codes with the properties. AUTO_MODEL_SIZE chooses Levels,
  /// AtomsPerLevel and FilterSizes for the volume (csc/ModelChoice.h: sizes from the scale of the
  /// structures, atoms from a probe dictionary) and, with a Seeds input, whether CSC adds to the
  /// input's features at all (csc/FamilyChoice.h). AUTO_CHEAPEST_MODELS needs the Seeds input and
  /// chooses from the strokes among the input's features alone, them with CSC at LevelResolution
  /// Pyramid, and them with CSC at Full, coding with the Levels, AtomsPerLevel and FilterSizes
  /// properties. The choice and its reasons are in the field data array AutoModel.
  vtkSetMacro(Auto, int);
  vtkGetMacro(Auto, int);
  ///@}

  ///@{
  /// The seed array of the optional Seeds input (port 2), which Auto uses to decide whether CSC
  /// adds to the features the input already carries. Default "Seeds".
  vtkSetStdStringFromCharMacro(SeedArray);
  vtkGetCharFromStdStringMacro(SeedArray);
  ///@}

  ///@{
  /// Also output Position_X/Y/Z features. Default on (the paper's 75-dimensional vector).
  vtkSetMacro(AppendPosition, bool);
  vtkGetMacro(AppendPosition, bool);
  vtkBooleanMacro(AppendPosition, bool);
  ///@}

  ///@{
  /// Seed of the random initial atoms, sub-volume sampling and blackout. Default 0.
  vtkSetMacro(RandomSeed, int);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /// Voxels the dictionary is learned on per level (whole grid when smaller, else a mosaic of
  /// sampled sub-volumes of about this size). Default 262144 (64^3).
  vtkSetMacro(LearningVoxels, int);
  vtkGetMacro(LearningVoxels, int);
  ///@}

  ///@{
  /// (advanced) Largest block, in voxels, the volume is coded in: 0 = automatic (the whole
  /// volume when it fits in memory, else blocks as large as memory allows; on N MPI ranks each
  /// rank's piece, in blocks if it does not fit); > 0 = blocks of at most this many voxels even
  /// when the whole would fit. Default 0.
  vtkSetClampMacro(BlockVoxels, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(BlockVoxels, vtkIdType);
  ///@}

  ///@{
  /// (advanced) How N MPI ranks code: SLABS (default) codes every level whole over the ranks'
  /// z-slabs (one process's features, 1/N of the coder's memory per rank); BLOCKS codes each
  /// rank's piece with a halo (BlockHalo), in blocks of BlockVoxels when set. One process
  /// ignores it. BlockVoxels > 0 on N ranks also means blocks.
  enum DistributedCodings
  {
    SLABS = 0,
    BLOCKS = 1
  };
  vtkSetClampMacro(DistributedCoding, int, SLABS, BLOCKS);
  vtkGetMacro(DistributedCoding, int);
  ///@}

  ///@{
  /// (advanced) Halo a block is coded with on every side, in atom widths of each level. Default 2:
  /// the solver's x-step couples voxels further than one atom (measured: 1 atom left block faces
  /// 7-10% of the features' spread off whole-volume coding, 2 atoms under 1%).
  vtkSetClampMacro(BlockHalo, double, 0.0, 16.0);
  vtkGetMacro(BlockHalo, double);
  ///@}

  ///@{
  /// (advanced) Folder where the feature arrays are kept in files instead of memory; empty
  /// (default) = in memory. For volumes whose features do not fit in memory: the volume is then
  /// coded in blocks (see BlockVoxels) and each block's features are written to the files, so
  /// memory holds one block's coding; the files need the features' size in free space and are
  /// deleted with the arrays. Reading them back (e.g. the Forest Classifier) goes at disk speed.
  vtkSetStdStringFromCharMacro(FeatureFolder);
  vtkGetCharFromStdStringMacro(FeatureFolder);
  ///@}

  /// Output 0 (features) and output 1 (dictionary).
  vtkImageData* GetOutput();
  vtkMultiBlockDataSet* GetDictionaryOutput();

  /// The input volume and the optional dictionary input.
  void SetInputData(vtkDataObject* input);
  void SetDictionaryConnection(vtkAlgorithmOutput* output);
  void SetDictionaryData(vtkDataObject* dictionary);
  void SetSeedsConnection(vtkAlgorithmOutput* output);

  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

protected:
  vtkHierarchicalCSCFeatures();
  ~vtkHierarchicalCSCFeatures() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  // marks the dictionary output as made for the features' piece request (see the .cxx)
  void MarkDictionaryMadeForFeatureRequest(vtkInformationVector* outputVector);
  // any ghost-level request is met by the dictionary, which every rank holds whole
  static constexpr int AllGhostLevels = 1 << 20;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  // one execution of RequestData: its steps and what they share (defined in the .cxx)
  struct Run;

  std::string ScalarsName = "Intensity";
  // the coding's settings: csc::filterDefaults() in the constructor
  int Levels;
  int AtomsPerLevel;
  std::vector<int> FilterSizes;
  double Lambda;
  double Rho;
  double Relaxation;
  int LearningIterations;
  int CodingIterations;
  double Tolerance;
  double BlackoutFraction;
  int Boundary;
  int LevelResolution;
  int Responses;
  int InitialAtoms;
  bool Normalize;
  bool Hierarchical;
  int RandomSeed;
  int LearningVoxels;
  int Auto = AUTO_OFF;
  bool AppendPosition = true;
  std::string SeedArray = "Seeds";
  vtkIdType BlockVoxels = 0;
  double BlockHalo = 2.0;
  int DistributedCoding = SLABS;
  std::string FeatureFolder;

private:
  vtkHierarchicalCSCFeatures(const vtkHierarchicalCSCFeatures&) = delete;
  void operator=(const vtkHierarchicalCSCFeatures&) = delete;
};

#endif
