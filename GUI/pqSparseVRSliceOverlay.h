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
 * Each Orthographic Slice View that shows the volume gets three more subsets, one per 2D pane,
 * kept on the view's SlicePosition (the voxel planes around it along the pane's normal, which the
 * view's cut at that position interpolates, and, when it is on a plane, the planes on each side of
 * it, so that the position is never on a face of the subset), with the same colours, toggle and
 * opacity: each
 * pane asks the forest for its own slice, and the live update draws the panes in its first step
 * with the painted slice. Before, the panes showed the forest's whole output, cut at the slice
 * positions, and so waited for every voxel to be predicted, as the 3D view does. A pane's subset
 * is also cut by the other panes, where it shows as a thin strip of the same prediction, and the
 * view's 3D pane shows the three thin slabs. Closing the view deletes its three subsets (they
 * stayed in the pipeline browser, still fed by the forest).
 */

#ifndef pqSparseVRSliceOverlay_h
#define pqSparseVRSliceOverlay_h

#include <QList>
#include <QObject>
#include <QPointer>

#include <memory>

class pqPipelineSource;
class pqRenderView;
class pqView;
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

  /// The Extract Subset of the painted slice (nullptr until created, or once deleted).
  pqPipelineSource* source() const;
  /// Every subset: the painted slice's and the Orthographic Slice Views' panes'.
  QList<pqPipelineSource*> sources() const;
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
  /// Shows (or hides) the panes' predictions in every Orthographic Slice View showing the volume.
  void followOrthographicViews();
  /// The panes' subsets to their views' slice positions.
  void followPanes();
  /// `view` is closing: its panes' subsets are deleted.
  void removePanes(pqView* view);
  void setShown(bool shown);

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
