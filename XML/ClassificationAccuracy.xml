<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ClassificationAccuracy"
                 class="vtkClassificationAccuracy"
                 label="Classification Accuracy">
      <Documentation
        short_help="Dice, precision, recall and confusion matrix of a classification."
        long_help="Compares a predicted label array with a ground-truth label array and tabulates the agreement per class.">
        Output: a table with one row per class (Class, Name, Dice, Precision, Recall,
        TruePositives, PredictedVoxels, TrueVoxels) followed by the confusion matrix, one column
        "Predicted name" per class (rows are true classes). Field data: MeanDice, the mean Dice
        over the classes that are not background (classes named background, outside or other;
        class 1 when the input names no class), the numbers of evaluated, ignored (true label 0
        or less) and unclassified voxels, and AccuracyNotes: a sentence for each thing to know
        (negative true labels, left out like 0; a truth that labels no voxel, so that every
        score is NaN; the classes whose Dice, Precision or Recall is NaN and why; why MeanDice is
        NaN), the first kinds also given as warnings. Open it in a Spreadsheet View. Both
        arrays must be on the input; to compare two datasets on the same grid, merge them first
        with Append Attributes.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1" />
        <Documentation>A dataset carrying both label arrays as point arrays.</Documentation>
      </InputProperty>
      <StringVectorProperty name="PredictedArray"
                            label="Predicted Array"
                            command="SetPredictedArrayName"
                            number_of_elements="1"
                            default_values="Label">
        <SparseVRArrayListDomain name="array_list" role="labels" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </SparseVRArrayListDomain>
        <Documentation>
          The predicted classes (the Forest Classifier's Label). A name the input lacks is refused
          with its arrays, never replaced by another. Repeated LabelNames get unique names
          ("same", "same_3") so that no class loses its row or column.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="TrueArray"
                            label="True Array"
                            command="SetTrueArrayName"
                            number_of_elements="1"
                            default_values="TrueLabel">
        <SparseVRArrayListDomain name="array_list" role="labels" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </SparseVRArrayListDomain>
        <Documentation>The ground truth (0 or less = not labeled, not counted).</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="SparseVR" />
        <View type="SpreadSheetView" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
