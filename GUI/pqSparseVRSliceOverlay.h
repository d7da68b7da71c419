/**
 * @class   pqSparseVRSliceOverlay
 * @brief   The current classification over the painted slice: each voxel its predicted class's colour.
 *
 * An Extract Subset of the Forest Classifier's output, one voxel thick, on the slice the grey
 * Slice representation shows (it follows that representation's Slice and SliceMode), shown in
 * the same view as a Slice coloured by the forest's Label array through the classes' colours.
 * Through Extract Subset the pipeline asks the forest for that slice only, and the forest then
 * predicts only its voxels (vtkForestClassifier), so the overlay is up to date long before the
 * whole volume is: the live update shows it first. Hidden until two classes have strokes (the
 * forest cannot classify before), and whenever the toggle is off.
 *
 * Each Orthographic Slice View that shows the volume gets the forest's output too, shown as its
 * slices (each 2D pane the prediction on its own slice) with the same colours, toggle and
 * opacity. Its panes cut the whole volume's prediction at the view's slice positions (a subset
 * per pane, kept at those positions, is not done), so the panes need every voxel predicted, as
 * the 3D view does; a view that also shows the seeds is drawn in the live update's first step,
 * which then waits for that prediction.
 */

#ifndef pqSparseVRSliceOverlay_h
#define pqSparseVRSliceOverlay_h

#include <QObject>
#include <QPointer>

#include <memory>

class pqPipelineSource;
class pqRenderView;
class vtkSMProxy;

class pqSparseVRSliceOverlay : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  /// The opacity of a new overlay: the grey slice stays readable under the class colours.
  static constexpr double DefaultOpacity = 0.4;

  /// The view whose 2D panes show the overlay as slices of the forest's output.
  static bool isOrthographicSliceView(vtkSMProxy* view);

  explicit pqSparseVRSliceOverlay(QObject* parent = nullptr);
  ~pqSparseVRSliceOverlay() override;

  /**
   * Creates the overlay of `forest` over the slice shown by `slice` (a Slice representation of
   * the forest's volume) in `view`, hidden; replaces any overlay made before. Part of the
   * caller's undo set (Classify).
   */
  void create(pqPipelineSource* forest, vtkSMProxy* slice, pqRenderView* view);

  /// The Extract Subset (nullptr until created, or once deleted).
  pqPipelineSource* source() const;
  pqRenderView* view() const;

  /// The toggle: off hides the overlay; on shows it once the classification exists.
  void setEnabled(bool enabled);
  bool isEnabled() const;
  void setOpacity(double opacity);
  double opacity() const;

  /// The classification exists (two classes have strokes): updates the slice's prediction
  /// (the forest predicts that slice only) and shows it, when enabled. Not an undoable edit.
  void update();

  /// There is no classification (fewer than two classes with strokes): hides the overlay.
  void hide();

private:
  void followSlice();
  /// Shows (or hides) the forest's prediction in every Orthographic Slice View showing the volume.
  void followOrthographicViews();
  void setShown(bool shown);

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
