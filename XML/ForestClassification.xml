<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ForestClassifier"
                 class="vtkForestClassifier"
                 label="Forest Classifier">
      <Documentation
        short_help="Classifies every voxel from seed voxels with a random forest."
        long_help="Trains a random forest on the features of the seed voxels and gives every voxel a probability per class.">
        Trains a random forest on the feature vectors of the labeled seed voxels (Seeds input:
        0 = not labeled, 1..L = classes) and classifies every voxel of the Input. The output is
        the Input plus one array Probability_name per class (name from the seeds' LabelNames,
        else classN, with characters other than A-Z, a-z, 0-9 and _ written as _ (ASCII) or
        U and the code point in hex, and _N added when another class has the name already;
        probabilities sum to 1 per voxel), Label (the most probable class),
        Confidence (its probability) and Uncertainty (1 minus the gap between the two most
        probable classes: where the next stroke helps most). Field data report the out-of-bag
        accuracy (OOBAccuracy), the importance of each feature (FeatureNames,
        FeatureImportance), the trees grown (NumberOfTrees) and the seconds spent quantising,
        training and predicting; the seeds' class colours (ClassColors, from the Seed Editor)
        pass on to the Probabilistic Volume. The volume's features are quantised to 8 bits once and kept,
        so drawing new strokes only re-trains and re-predicts. A consumer asking for part of
        the volume (Extract Subset of one slice, as the painting panel's prediction overlay)
        before the whole volume is predicted gets that part only, with the prediction's arrays:
        the forest trains on every seed but predicts only those voxels. Once the whole volume
        is predicted (for the same forest), a part request gets the whole output, with every
        input array, for the consumer to crop. A volume whose features would not fit in memory
        is streamed (StreamVoxels): Filter Bank Features and Intensity Features compute one
        z-slab at a time, the forest and its labels are the whole-volume path's bit for bit,
        and the output then holds the classification arrays only. Set ModelFileName to
        save the forest for Apply Forest. A second output port, Preview, holds a coarse preview
        of the whole classification (PreviewVoxels), for a view to show first.
      </Documentation>
      <OutputPort name="Classification" index="0">
        <Documentation>
          The classification (see above).
        </Documentation>
      </OutputPort>
      <OutputPort name="Preview" index="1">
        <Documentation>
          A coarse preview of the whole classification: the voxels at a stride s on every axis
          (PreviewVoxels), on a grid of the same origin and s times the spacing, with the
          classification's arrays, whose values are the full output's at those voxels bit for
          bit. It is predicted from the feature codes the forest holds (the whole volume's, or a
          stream's kept codes once they cover every plane) in 1/s^3 of the prediction's time,
          and is empty when those codes are not complete (a streamed volume's first
          classification). Field data: the classification's and PreviewStride (s, 0 when empty).
          Updating one port leaves the other as it was.
        </Documentation>
      </OutputPort>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="feature_arrays" attribute_type="point" number_of_components="1" />
        <Documentation>
          The volume with feature arrays (from Hierarchical CSC Features or Intensity Features).
        </Documentation>
      </InputProperty>
      <InputProperty name="Seeds" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="seed_arrays" attribute_type="point" number_of_components="1" />
        <Documentation>
          A seed dataset on the Input's grid (Scribble or Seeds From Labels): an integer point
          array, 0 = not labeled, 1..L = classes, and optionally LabelNames field data.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="FeatureArrays"
                            label="Feature Arrays"
                            command="AddFeatureArray"
                            clean_command="ClearFeatureArrays"
                            repeat_command="1"
                            number_of_elements_per_command="1">
        <ArrayListDomain name="array_list"
                         input_domain_name="feature_arrays"
                         key_locations="vtkSparseVRKeys"
                         key_names="FEATURE_ARRAY"
                         key_strategies="need_key">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The feature arrays to train on. The list shows the arrays marked as SparseVR features
          and all of them are selected by default; an empty selection also means all of them.
          The forest uses them in the order of their names, whatever the order given, so the same
          arrays always give the same forest (and FeatureNames lists them in that order).
        </Documentation>
        <Hints>
          <WidgetHeight number_of_rows="8" />
        </Hints>
      </StringVectorProperty>
      <StringVectorProperty name="SeedArray"
                            label="Seed Array"
                            command="SetSeedArray"
                            number_of_elements="1"
                            default_values="Seeds">
        <SparseVRArrayListDomain name="array_list" role="labels" input_domain_name="seed_arrays">
          <RequiredProperties>
            <Property name="Seeds" function="Input" />
          </RequiredProperties>
        </SparseVRArrayListDomain>
        <Documentation>
          The point array of the Seeds input holding the seed labels (0 = not labeled, 1..L). A
          name the Seeds input lacks is refused with its arrays, never replaced by another.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfTrees"
                         label="Number Of Trees"
                         command="SetNumberOfTrees"
                         number_of_elements="1"
                         default_values="100">
        <IntRangeDomain name="range" min="0" max="1000" />
        <Documentation>
          Trees in the forest (a negative count is refused). 0 = automatic: trees are grown in batches of 10 until, over one
          batch, the out-of-bag accuracy improves by less than 0.2 points and the classes given
          to 4096 unlabeled voxels spread over the volume change by less than 2 % of each class
          (at most 200). Strokes are interior voxels whose out-of-bag accuracy is often perfect
          after a few trees, while the voxels between them still change: the second rule waits
          for those. NumberOfTrees, OOBAccuracyCurve and LabelChangeCurve in the output's field
          data tell how many were grown and why.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxDepth"
                         label="Max Depth"
                         command="SetMaxDepth"
                         number_of_elements="1"
                         default_values="16">
        <IntRangeDomain name="range" min="0" max="64" />
        <Documentation>
          Deepest level a tree grows to; 0 = unlimited (as scikit-learn's default). Prediction
          time grows with the depth: on the forest benchmark, depth 16 kept the held-out accuracy
          of unlimited trees within 0.1 point (20,000 and 168,000 seeds) and predicted 1.1 to 1.7
          times faster; on the synthetic scenes' few thousand seeds it never binds.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MinSamplesLeaf"
                         label="Min Samples Leaf"
                         command="SetMinSamplesLeaf"
                         number_of_elements="1"
                         default_values="1">
        <IntRangeDomain name="range" min="1" max="1000" />
        <Documentation>
          Smallest number of seed voxels a leaf may hold (at least 1). More than half the seeds is
          refused (no tree could split); when no tree finds a split (MeanTreeDepth 0) the filter
          warns that every voxel gets the same class.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FeaturesPerSplit"
                         label="Features Per Split"
                         command="SetFeaturesPerSplit"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="-1" max="1000" />
        <Documentation>
          Features drawn at random for each split; 0 = the square root of the number of features;
          -1 = mixed: every other tree draws 2 features per split, the others a quarter of them.
          The mix lets features that separate the strokes less sharply than others but the rest of
          the volume better take part, as CSC's shape features beside the filter bank's: on the
          default pipeline's features it raised mean Dice on structures of equal intensity
          (BallsAndRods +0.026, Tubes +0.016, Helix +0.023) and lowered it on nested shells
          (-0.019); on a few features (under about 30) it is worse.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BalanceClasses"
                         label="Balance Classes"
                         command="SetBalanceClasses"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Weight every class inversely to its number of seeds, so that a class with few strokes
          counts as much as one with many. It helps thin structures that get few seeds, and
          over-predicts small classes elsewhere; off by default.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RandomSeed"
                         label="Random Seed"
                         command="SetRandomSeed"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" />
        <Documentation>
          Seed of the bootstrap samples and feature draws; the result does not depend on the
          number of threads.
        </Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="StreamVoxels"
                            label="Stream Voxels"
                            command="SetStreamVoxels"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <Documentation>
          How the features are read. 0 (default): the whole volume at once when it fits in
          memory, else streamed in z-slabs as thick as a third of the memory the classification
          arrays (of the seeds' classes) and the kept codes leave (at most a quarter of all), with
          a warning saying so
          (Filter Bank Features and Intensity Features then compute one slab at a time, so a
          volume whose features do not fit in memory is classified all the same). A positive
          value streams in slabs of at most that many voxels (at least one z plane); -1 never
          streams. A streamed classification is the whole-volume one bit for bit; its output
          holds the classification arrays only, on the extent asked for. When not even one z
          plane of features fits beside the classification arrays, the filter refuses, naming
          what it needs and how many z planes an Extract Subset may have to fit. On several MPI
          ranks every rank streams the slabs of its own piece (slabs of at most that many voxels
          each; 0: when some rank's piece would not fit), the forest is trained once from every
          rank's slabs, and the result is one process's.
        </Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="KeepStreamedCodes"
                         label="Keep Streamed Codes"
                         command="SetKeepStreamedCodes"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Keep the 8-bit codes of a streamed classification's slabs when a third of the available
          memory holds the whole volume's (a quarter of its features' floats): once every plane
          is coded, another stroke or another forest trains and predicts from them and computes
          no features. Off: memory holds one slab's features and the outputs only. On several MPI
          ranks each rank keeps the codes of its own piece (when a third of its memory holds
          them), and another stroke uses them once every rank holds all of its piece's.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ProbabilityPrecision"
                         label="Probability Precision"
                         command="SetProbabilityPrecision"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Float" />
          <Entry value="1" text="8-bit" />
          <Entry value="2" text="Automatic" />
        </EnumerationDomain>
        <Documentation>
          How Probability_name, Confidence and Uncertainty are stored (Label is an int in every
          case). Float: 4 bytes a value. 8-bit: unsigned char round(255 p), with the array
          information key VALUE_SCALE 1/255 (p = value/255, within 0.002); the Label is taken
          from the float probabilities, so it is the same as in Float. For 3 classes a voxel
          takes 24 bytes in float, 9 in 8 bits. Automatic (default): float wherever the float
          arrays fit (a volume streamed in slabs keeps float while the float arrays and one z
          plane of features fit), else 8-bit with a warning naming the bytes of both; when not
          even the 8-bit arrays fit, the refusal names what would. The Probabilistic Volume
          composes 8-bit probabilities directly, without a float copy.
        </Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="PreviewVoxels"
                            label="Preview Voxels"
                            command="SetPreviewVoxels"
                            number_of_elements="1"
                            default_values="2097152"
                            panel_visibility="advanced">
        <Documentation>
          The most voxels the coarse preview (output port Preview) may have: its stride is the
          smallest s at which the voxels at stride s on every axis are at most this many.
          Default 2097152 (128^3): a 512^3 volume previews at stride 4 and a 256^3 one at
          stride 2; a volume of at most this many voxels needs no preview (the port is empty,
          the painting panel's 3D view then shows the full resolution only). 0: no preview.
        </Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="PreviewStride"
                         command="GetPreviewStride"
                         information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>
          The preview's stride for the current volume: 2 or more when the Preview port holds a
          preview, 1 when the volume is within PreviewVoxels, 0 with PreviewVoxels 0.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ModelFileName"
                            label="Model File Name"
                            command="SetModelFileName"
                            number_of_elements="1"
                            default_values="">
        <FileListDomain name="files" />
        <Documentation>
          File the trained forest is saved to, for Apply Forest; empty = not saved.
        </Documentation>
        <Hints>
          <AcceptAnyFile />
          <FileChooser extensions="svrf" file_description="SparseVR forest" />
        </Hints>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="SparseVR" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="ApplyForest"
                 class="vtkApplyForest"
                 label="Apply Forest">
      <Documentation
        short_help="Classifies a volume with a forest saved by the Forest Classifier."
        long_help="Loads a saved forest and classifies every voxel of a volume that carries the same feature arrays.">
        Loads a forest saved by the Forest Classifier (its ModelFileName) and classifies every
        voxel of the input, which must carry the feature arrays the forest was trained on, by
        name: e.g. the next time step or a second scan, processed by the same feature filters
        with the same settings. The features are quantised with the bin edges stored in the
        model, so the training volume gets the probabilities the Forest Classifier gave it.
        A model whose features are not all in the input is refused with a message naming them,
        and a damaged file (its length or CRC-32 checksum does not match) or one of format
        version 1 (saved before models carried a checksum) is refused naming the file.
        The output arrays are those of the Forest Classifier.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>The volume with the feature arrays the forest was trained on.</Documentation>
      </InputProperty>
      <StringVectorProperty name="ModelFileName"
                            label="Model File Name"
                            command="SetModelFileName"
                            number_of_elements="1"
                            default_values="">
        <FileListDomain name="files" />
        <Documentation>The forest file saved by the Forest Classifier.</Documentation>
        <Hints>
          <FileChooser extensions="svrf" file_description="SparseVR forest" />
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="ProbabilityPrecision"
                         label="Probability Precision"
                         command="SetProbabilityPrecision"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Float" />
          <Entry value="1" text="8-bit" />
          <Entry value="2" text="Automatic" />
        </EnumerationDomain>
        <Documentation>
          How Probability_name, Confidence and Uncertainty are stored (Label is an int in every
          case). Float: 4 bytes a value. 8-bit: unsigned char round(255 p), with the array
          information key VALUE_SCALE 1/255 (p = value/255, within 0.002); the Label is taken
          from the float probabilities, so it is the same as in Float. For 3 classes a voxel
          takes 24 bytes in float, 9 in 8 bits. Automatic (default): float wherever the float
          arrays fit (a volume streamed in slabs keeps float while the float arrays and one z
          plane of features fit), else 8-bit with a warning naming the bytes of both; when not
          even the 8-bit arrays fit, the refusal names what would. The Probabilistic Volume
          composes 8-bit probabilities directly, without a float copy. As the Forest
          Classifier's; Apply Forest's memory guard counts the codes of the model's features
          and the arrays.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="SparseVR" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
