<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SeedsFromLabels"
                 class="vtkSeedsFromLabels"
                 label="Seeds From Labels">
      <Documentation
        short_help="Simulates a user's scribbles from a label volume."
        long_help="Makes a seed (scribble) dataset from a ground-truth label array, like a user stroking a few slices.">
        Picks a few slices normal to an axis on which every class appears, takes each class's
        interior on them (eroded, so that seeds stay away from boundaries as a careful user's
        strokes do) and keeps a random part of it. This is the paper's "voxel selection (N
        slices)". The output is the input plus an integer point array (default Seeds): 0 = not
        labeled, 1..L = classes; field data SeedSlices and SeedsPerClass tell where and how
        many seeds were placed. Use it as the Seeds input of the Forest Classifier.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1" />
        <Documentation>Image data with a label array (e.g. a Synthetic Scene's TrueLabel).</Documentation>
      </InputProperty>
      <StringVectorProperty name="LabelArray"
                            label="Label Array"
                            command="SetLabelArrayName"
                            number_of_elements="1"
                            default_values="TrueLabel">
        <SparseVRArrayListDomain name="array_list" role="labels" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </SparseVRArrayListDomain>
        <Documentation>
          The point array of classes to draw seeds from (integer, or whole-valued floats; values
          of 0 or less are never seeded). A name the input lacks is refused with its arrays, never
          replaced by another.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="SliceAxis"
                         label="Slice Axis"
                         command="SetSliceAxis"
                         number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="X" />
          <Entry value="1" text="Y" />
          <Entry value="2" text="Z" />
        </EnumerationDomain>
        <Documentation>The seeded slices are normal to this axis.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfSlices"
                         label="Number Of Slices"
                         command="SetNumberOfSlices"
                         number_of_elements="1"
                         default_values="3">
        <IntRangeDomain name="range" min="1" max="64" />
        <Documentation>
          How many slices receive seeds, spread evenly over the slices on which every class
          appears.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ErosionRadius"
                         label="Erosion Radius"
                         command="SetErosionRadius"
                         number_of_elements="1"
                         default_values="2">
        <IntRangeDomain name="range" min="0" max="16" />
        <Documentation>
          Seeds lie at least this many voxels inside their class (in every direction). A class
          too thin for it keeps its deepest voxels instead, so that every class gets seeds.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Fraction"
                            label="Fraction"
                            command="SetFraction"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0.0001" max="1" />
        <Documentation>
          Share of each class's eroded interior on a slice that becomes seeds (chosen at random).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxSeedsPerClassAndSlice"
                         label="Max Seeds Per Class And Slice"
                         command="SetMaxSeedsPerClassAndSlice"
                         number_of_elements="1"
                         default_values="300">
        <IntRangeDomain name="range" min="0" />
        <Documentation>Upper bound on seeds per class and slice; 0 means no bound.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RandomSeed"
                         label="Random Seed"
                         command="SetRandomSeed"
                         number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0" />
        <Documentation>Seed of the random choice of seed voxels.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="SeedArrayName"
                            label="Seed Array Name"
                            command="SetSeedArrayName"
                            number_of_elements="1"
                            default_values="Seeds"
                            panel_visibility="advanced">
        <Documentation>Name of the output seed array.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="SparseVR" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="ScribbleSeeds"
                 class="vtkScribbleSeeds"
                 label="Scribble">
      <Documentation
        short_help="Rasterises strokes into a seed volume."
        long_help="Turns lines drawn in the view (e.g. with a Poly Line Source) into labeled seed voxels on the grid of a volume.">
        Every line, polyline and vertex of the Strokes input is drawn with a ball brush into an
        integer seed array on the grid of the Input image. Chain one Scribble per class: when
        the input already has the seed array, strokes are drawn on top of it, and later strokes
        win where they overlap. A stroke dataset with an integer cell array named Label gives
        each of its cells that label instead of the Label property. Label 0 erases seeds. The
        output is the input image plus the seed array; use it as the Seeds input of the Forest
        Classifier. Strokes are mapped to voxels through the Input's origin, spacing and
        direction matrix (an oblique scan), the radius in world units, and each segment is
        clipped to the volume first, so a line reaching far outside paints its part inside. A
        seed array already on the Input with negative values is refused.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>
          The reference volume: seeds are made on its grid. If it carries the seed array (e.g. it
          is another Scribble), the strokes are added to those seeds.
        </Documentation>
      </InputProperty>
      <InputProperty name="Strokes"
                     command="AddInputConnection"
                     clean_command="RemoveAllStrokes"
                     port_index="1"
                     multiple_input="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          One or more polygonal datasets whose lines, polylines and vertices are the strokes,
          drawn in the order given.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="Label"
                         label="Label"
                         command="SetLabel"
                         number_of_elements="1"
                         default_values="1">
        <IntRangeDomain name="range" min="0" />
        <Documentation>Class given to the strokes (1..L; 0 erases).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BrushRadius"
                            label="Brush Radius"
                            command="SetBrushRadius"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Radius of the ball brush in world units. Values below half the smallest voxel spacing
          are raised to it, and every voxel whose cell a stroke crosses is marked too, so a
          stroke always marks a connected path of voxels (on anisotropic grids as well).
        </Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="SeedArrayName"
                            label="Seed Array Name"
                            command="SetSeedArrayName"
                            number_of_elements="1"
                            default_values="Seeds"
                            panel_visibility="advanced">
        <Documentation>Name of the seed array read from the input (when present) and written.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="SparseVR" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
