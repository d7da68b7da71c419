/**
 * @class   pqSparseVRPipelineBuilder
 * @brief   The one-step "Classify": the default pipeline for a volume, laid out to paint on.
 *
 * classify() builds, for the active volume, features (Filter Bank Features -> Hierarchical CSC
 * Features, or on a volume too large for that the order or the features that fit: see
 * createDefaultFeatures) and the Seed Editor -> Forest Classifier, shows the volume as a grey slice with the
 * prediction overlay (pqSparseVRSliceOverlay, hidden until two classes have strokes) and the
 * seeds over it (categorical, 0 transparent) in the active render view, splits the layout for a
 * render view where the Forest Classifier's output appears as Probabilistic Volume once two
 * classes have strokes, and computes the features (with progress; the progress bar's abort
 * button stops them). One undo step.
 */

#ifndef pqSparseVRPipelineBuilder_h
#define pqSparseVRPipelineBuilder_h

#include <QList>
#include <QPointer>
#include <QString>

class pqDataRepresentation;
class pqOutputPort;
class pqPipelineSource;
class pqRenderView;
class pqSparseVRSliceOverlay;
class pqView;

class pqSparseVRPipelineBuilder
{
public:
  struct Pipeline
  {
    QPointer<pqPipelineSource> Volume;
    int Port = 0;
    QPointer<pqPipelineSource> Features;
    /// why the features are not the bank then CSC, or are not computed at Classify (empty when
    /// they are)
    QString FeaturesNotice;
    QPointer<pqPipelineSource> Editor;
    QPointer<pqPipelineSource> Forest;
    QPointer<pqRenderView> PaintView;
    QPointer<pqRenderView> ClassificationView;
  };

  /// The forest size Classify sets (see classify()).
  static constexpr int LivePaintingTrees = 30;

  struct DefaultFeatures
  {
    /// the filter the forest reads
    pqPipelineSource* Last = nullptr;
    /// the filter Classify computes whole (the last, CSC when only it fits whole, or none)
    pqPipelineSource* ComputeAtClassify = nullptr;
    QString Notice;
  };

  /**
   * The features Classify computes. THE one place that chooses them: Filter Bank Features, then
   * Hierarchical CSC Features on its output, each with its defaults; where the server's memory
   * does not hold them whole (the DefaultFeaturesPlan proxy, vtkDefaultFeaturesPlan), CSC first
   * and the bank after it, streamed by the forest, or the bank alone, with a notice saying why.
   */
  static DefaultFeatures createDefaultFeatures(pqPipelineSource* volume, int port);

  /// Builds and shows the pipeline for `volume`, the prediction overlay in `overlay`; on failure
  /// returns an empty Pipeline and says why in `error`.
  static Pipeline classify(pqOutputPort* volume, pqSparseVRSliceOverlay* overlay, QString& error);

  /// Shows `forest` as Probabilistic Volume in `view` (resetting its camera to the volume's
  /// bounds) and returns it. The forest is not updated here: the caller's render does it.
  static pqDataRepresentation* showClassification(pqPipelineSource* forest, pqRenderView* view);

  /// A new Probabilistic Volume representation of `source`'s `port` in `view`, `visible` or not,
  /// made as the pipeline controller's Show makes one but without the update Show runs first
  /// (that updates every output port: the Forest Classifier's whole volume before its preview).
  static pqDataRepresentation* showProbabilisticVolume(pqPipelineSource* source, int port, pqView* view, bool visible);

  /// The Forest Classifiers whose Seeds input is `editor`'s output.
  static QList<pqPipelineSource*> classifiersOf(pqPipelineSource* editor);

  /// True for a Seed Editor proxy.
  static bool isSeedEditor(pqPipelineSource* source);
};

#endif
