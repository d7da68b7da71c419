/**
 * @class   vtkForestClassifier
 * @brief   Random-forest classification of every voxel from seed voxels ("Forest Classifier").
 *
 * Input 0 ("Input") is a volume with per-voxel feature arrays (Hierarchical CSC Features,
 * Intensity Features, ...); input 1 ("Seeds") is a seed dataset on the same grid: an integer
 * point array (SeedArray, default "Seeds"; 0 = not labeled, 1..L = classes) and optionally a
 * field-data "LabelNames". The features used are the FeatureArrays given; none given means
 * every point array marked vtkSparseVRKeys::FEATURE_ARRAY (so ground truth, seeds and raw
 * intensity are used only when named). The forest is trained on the seeds and classifies every
 * voxel.
 *
 * Output: the input plus one float point array per class, Probability_<name> (name from
 * LabelNames, else class<c>, by sparsevr::classArrayNames: [A-Za-z0-9_] kept, other ASCII '_',
 * other characters U<hex code point>, a name another class maps to as well gets _<c>; values in
 * [0, 1] summing to 1 per voxel), Label (int, most probable class; ties to the lower class),
 * Confidence (its probability) and Uncertainty (1 - (p_first - p_second)). Field data:
 * LabelNames (the class names used), OOBAccuracy, FeatureNames and FeatureImportance (mean
 * decrease in impurity, sums to 1), NumberOfTrees (trees grown), OOBAccuracyCurve and
 * LabelChangeCurve (automatic size only), MeanTreeDepth, SeedsPerClass, QuantiseSeconds, TrainSeconds, PredictSeconds, and
 * Recomputed (3 ints: features quantised, forest trained, voxels predicted in this execution),
 * and the Seeds' ClassColors when they have them (the Seed Editor's: the Probabilistic Volume's
 * default class colours).
 *
 * ProbabilityPrecision: Probability_<class>, Confidence and Uncertainty in float (0), in 8 bits
 * (1: unsigned char round(255 p), VALUE_SCALE 1/255; the Label, taken from the float
 * probabilities, is the same) or Automatic (2, the default: float where the float arrays fit,
 * else 8-bit with a warning naming both sizes). The memory guards and the stream's plan count
 * the precision chosen.
 *
 * Output port 1 ("Preview"): the coarse preview of the classification, for a view to show the
 * whole volume first: the voxels at a stride s on every axis (the smallest s at which at most
 * PreviewVoxels voxels remain; forest/StridedCodes), on a grid of the same origin and s times the
 * spacing, with the same arrays, whose values are the full output's at those voxels bit for bit.
 * It is predicted from the codes the forest holds: the whole-volume path's, or a stream's kept
 * codes once they cover every plane; before that (a streamed volume's first classification) it
 * is empty rather than a prediction of other codes. Field data: the classification's, and
 * PreviewStride (s, or 0 when the port holds no preview). An execution for one port leaves the
 * other untouched (DATA_NOT_GENERATED), so the preview costs 1/s^3 of the prediction and the
 * full output stays current. When the volume has at most PreviewVoxels voxels (or
 * PreviewVoxels is 0) no preview is needed: the port's whole extent is empty. Not on several
 * MPI ranks yet (the port stays empty).
 *
 * Caching: the volume's 8-bit feature codes are kept while the feature arrays are the same
 * (pointer and modification time), the trained forest while the codes, seed labels and forest
 * parameters are the same, and the prediction while the forest and codes are. So new strokes
 * only re-train and re-predict, and changing ModelFileName only saves. The codes take one byte
 * per voxel and feature (1.26 GB for 256^3 x 75).
 *
 * Bad seeds (none, one class only, negative labels, labels above 255, non-integer values,
 * another grid) and NaN features are refused with an error; classes without seeds get
 * probability 0 and a warning; a class with a single seed voxel trains (with a warning that
 * its probabilities rest on one voxel).
 */

#ifndef vtkForestClassifier_h
#define vtkForestClassifier_h

#include "SparseVRFiltersModule.h"
#include "vtkImageAlgorithm.h"

#include <memory>
#include <string>
#include <vector>

class vtkForestStream;
struct vtkForestStreamBudget;

class SPARSEVRFILTERS_EXPORT vtkForestClassifier : public vtkImageAlgorithm
{
public:
  static vtkForestClassifier* New();
  vtkTypeMacro(vtkForestClassifier, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Feature arrays to use, in this order. None = every array marked as a feature.
  void AddFeatureArray(const char* name);
  void ClearFeatureArrays();
  int GetNumberOfFeatureArrays() const { return static_cast<int>(this->FeatureArrays.size()); }
  const char* GetFeatureArray(int i) const;
  ///@}

  ///@{
  /// Name of the seed array on the Seeds input. Default "Seeds".
  vtkSetStdStringFromCharMacro(SeedArray);
  vtkGetCharFromStdStringMacro(SeedArray);
  ///@}

  ///@{
  /// Number of trees; 0 = automatic (grow batches of 10 until, over a batch, the out-of-bag
  /// accuracy improves by less than 0.2 points and the classes given to 4096 unlabeled voxels
  /// spread over the volume change by less than 2 % of each class; at most 200). Default 100.
  vtkSetMacro(NumberOfTrees, int);
  vtkGetMacro(NumberOfTrees, int);
  ///@}

  ///@{
  /// Maximum tree depth; 0 = unlimited. Default 16: on the forest benchmark (20k and 168k
  /// seeds) within 0.1 point of unlimited trees' held-out accuracy, with shorter prediction paths.
  vtkSetMacro(MaxDepth, int);
  vtkGetMacro(MaxDepth, int);
  ///@}

  ///@{
  /// Minimum number of (distinct) seeds per leaf. Default 1.
  vtkSetMacro(MinSamplesLeaf, int);
  vtkGetMacro(MinSamplesLeaf, int);
  ///@}

  ///@{
  /// Features tried per split; 0 = floor(sqrt(number of features)). Default 0.
  vtkSetMacro(FeaturesPerSplit, int);
  vtkGetMacro(FeaturesPerSplit, int);
  ///@}

  ///@{
  /// Weight classes inversely to their number of seeds. Default off (as scikit-learn): on the five
  /// synthetic scenes (48^3, Seeds From Labels, default CSC features, 100 trees) it raised the
  /// Dice of thin, rarely seeded classes (Tubes' branches, BallsAndRods' rods) but lowered the
  /// mean Dice from 0.737 to 0.704 by over-predicting small classes elsewhere.
  vtkSetMacro(BalanceClasses, bool);
  vtkGetMacro(BalanceClasses, bool);
  vtkBooleanMacro(BalanceClasses, bool);
  ///@}

  ///@{
  /// Seed of the bootstrap and feature draws. Default 0.
  vtkSetMacro(RandomSeed, int);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /// File the trained forest is saved to (for Apply Forest); empty = not saved. Default empty.
  vtkSetStdStringFromCharMacro(ModelFileName);
  vtkGetCharFromStdStringMacro(ModelFileName);
  ///@}

  ///@{
  /// How the features are read. 0 (default): the whole volume at once when it fits in memory,
  /// else streamed in z-slabs as thick as a third of the memory the classification arrays and
  /// the kept codes leave (at most a quarter of all), decided from what the producers above say
  /// a voxel costs (Filter Bank Features and Intensity Features compute only what they are
  /// asked for); a positive value streams in slabs of at most that many voxels
  /// (at least one z plane); -1 never streams. Streaming gives the labels and probabilities of the
  /// whole-volume path bit for bit; its output holds the classification arrays only (not the
  /// input's arrays), on the requested extent. On several MPI ranks every rank streams the slabs
  /// of its own piece, of at most that many voxels each (vtkForestStream); 0 streams when some
  /// rank's piece would not fit.
  vtkSetMacro(StreamVoxels, vtkIdType);
  vtkGetMacro(StreamVoxels, vtkIdType);
  ///@}

  ///@{
  /// Keep the 8-bit codes of a streamed classification's slabs when a third of the available
  /// memory holds the whole volume's (a quarter of its features' floats): once every plane is
  /// coded, another stroke or forest trains and predicts from them and computes no features.
  /// On N ranks each rank keeps those of its own piece (vtkForestStream). Off: memory holds one
  /// slab's features and the outputs only. Default on.
  vtkSetMacro(KeepStreamedCodes, bool);
  vtkGetMacro(KeepStreamedCodes, bool);
  vtkBooleanMacro(KeepStreamedCodes, bool);
  ///@}

  ///@{
  /// How Probability_<class>, Confidence and Uncertainty are stored (vtkForestHelpers::Precision):
  /// 0 Float, 1 8-bit (unsigned char round(255 p), array information VALUE_SCALE 1/255; Label as
  /// in float), 2 Automatic (default): float where the float arrays fit in memory (streamed or
  /// not), else 8-bit, with a warning naming the bytes of both.
  vtkSetMacro(ProbabilityPrecision, int);
  vtkGetMacro(ProbabilityPrecision, int);
  ///@}

  ///@{
  /// The most voxels the coarse preview on output port 1 may have: its stride is the smallest
  /// at which the voxels at that stride on every axis are at most this many. 0: no preview.
  /// Default 2097152 (128^3): 512^3 previews at stride 4, 256^3 at stride 2, and a volume of at
  /// most 128^3 voxels (ct-tooth) needs none.
  vtkSetClampMacro(PreviewVoxels, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(PreviewVoxels, vtkIdType);
  ///@}

  /// The preview's stride for the volume of the last REQUEST_INFORMATION: at least 2 when output
  /// port 1 holds a preview, 1 when the volume is within PreviewVoxels, 0 without a volume or
  /// with PreviewVoxels 0.
  vtkGetMacro(PreviewStride, int);

  /// Each execution makes only the port it was asked for (the other is marked not generated).
  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  /// Drops the cached codes, forest and prediction (they are rebuilt on the next update).
  void ReleaseCaches();

protected:
  vtkForestClassifier();
  ~vtkForestClassifier() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  /// vtkSparseVRStreamingExecutive: a failed input ends the stream's loop instead of spinning.
  vtkExecutive* CreateDefaultExecutive() override;
  /// Output port 1's whole extent and spacing: the preview's grid.
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// RequestUpdateExtent for output port 1: which codes the preview is predicted from, and
  /// the features asked for accordingly (the whole volume for the whole-volume path, else
  /// what the input holds, so that nothing is computed for the preview).
  void RequestPreviewUpdateExtent(vtkInformation* featuresInfo, vtkInformation* outInfo);
  /// RequestData for output port 1 from a stream's kept codes, or an empty preview.
  int RequestStreamedPreview(vtkInformationVector** inputVector, vtkInformationVector* outputVector);
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestStreamedData(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  /// The slab thickness when this update is streamed, 0 for the whole-volume path, -1 when not
  /// even one plane of features fits beside the classification (StreamRefusal says why).
  int StreamPlanes(vtkInformation* featuresInfo, vtkInformation* outInfo);
  /// RequestStreamedData on N ranks (collective: vtkForestStream::ExecuteRanks).
  int RequestStreamedDataOnRanks(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector);
  /// The features' identity for a stream: anything modified above the features input.
  vtkMTimeType FeaturesKey();
  /// What a running stream was started for (the features' pipeline time, this filter's time,
  /// the requested extent): a stream is continued only for the same.
  std::string StreamKey(vtkInformation* outInfo);

  friend class vtkForestStream;
  /// A warning (nothing when empty), for the stream.
  void WarnNotice(const std::string& text);
  /// Progress of a stream; throws sparsevr::Cancelled when the user aborted.
  void CheckStreamAbort(double fraction);

  std::vector<std::string> FeatureArrays;
  std::string SeedArray = "Seeds";
  int NumberOfTrees = 100;
  int MaxDepth = 16;
  int MinSamplesLeaf = 1;
  int FeaturesPerSplit = 0;
  bool BalanceClasses = false;
  int RandomSeed = 0;
  vtkIdType StreamVoxels = 0;
  bool KeepStreamedCodes = true;
  int ProbabilityPrecision = 2; // vtkForestHelpers::AutomaticPrecision
  vtkIdType PreviewVoxels = 2097152;
  std::string ModelFileName;

private:
  vtkForestClassifier(const vtkForestClassifier&) = delete;
  void operator=(const vtkForestClassifier&) = delete;

  struct Cache;
  std::unique_ptr<Cache> Cached;
  std::unique_ptr<vtkForestStream> Stream;
  bool AutomaticStream = false;    // StreamVoxels 0 chose to stream this update
  std::unique_ptr<vtkForestStreamBudget> StreamBudget; // what that choice weighed
  std::string StreamRefusal;       // why this update cannot classify at all (not even one plane fits)
  double StreamCodesBudget = -1.0; // bytes the stream's kept codes may take (vtkForestStream::Start)
  std::string RunningStreamKey;
  int PreviewStride = 0;
  /// Where this update's preview comes from (RequestPreviewUpdateExtent).
  enum class PreviewCodes { None, WholeVolume, KeptStreamCodes };
  PreviewCodes PreviewFrom = PreviewCodes::None;
};

#endif
