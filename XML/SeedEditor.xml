<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SeedEditor"
                 class="vtkSeedEditor"
                 label="Seed Editor">
      <Documentation
        short_help="Paints classes on the slices of a volume: the seeds of the Forest Classifier."
        long_help="Rasterises painted strokes (brush, eraser, region grow) into a seed volume on the grid of the input volume.">
        The output is image data on the Input's grid with an integer point array Seeds (0 = not
        labeled, 1..L = classes) and field data LabelNames, ClassColors, SeedsPerClass and
        SeededClasses; use it as the Seeds input of the Forest Classifier. Every edit is a
        property (ClassNames, ClassColors, Strokes), so Edit > Undo, state files (.pvsm and
        Python states) and Python traces replay it. In the GUI the SparseVR Painting panel paints with the mouse on the
        slice shown in a render view and writes Strokes; from Python, append to Strokes.
        A brush or erase stroke on axis a paints only within the slice of voxels nearest to
        its points' coordinate on a (to their mean, if a script gives points on several
        slices; such a stroke outside the volume is reported naming their slices): every voxel whose centre is within the radius of the
        stroke (measured in that slice) and every voxel the stroke crosses, so radius 0 still
        marks the voxels under the stroke on any grid, anisotropic ones included. Axes and
        slices are the volume's own: on a volume with a direction matrix (an oblique scan)
        world coordinates are mapped to voxels through origin, spacing and direction, and axis
        a is the image's axis a (the SparseVR Painting panel refuses such a volume by name:
        resample it first, or give its Strokes from Python). Every stroke is clipped to the volume before it is painted, so
        a stroke reaching far outside paints its part inside and costs no more than that. Bad
        strokes (malformed values, classes without a name, strokes outside the volume, with
        their real coordinates) are reported in one message naming each stroke's index,
        counted from 0; the other strokes still apply. The inputs are never modified.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1" optional="1" />
        <Documentation>
          The volume to paint on: the seeds are made on its grid, and region grows compare its
          Scalars array.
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
        <Hints>
          <Optional />
        </Hints>
        <Documentation>
          Optional: a seed volume to start from, on the same grid as Input (another Seed Editor,
          Seeds From Labels, a label volume read from disk) with the integer array named by
          Seed Array Name; the strokes are painted on top of it. Seeds on another grid (whole
          extent, origin, spacing or direction matrix) are refused, naming both grids, and so
          are negative seed values (seeds are 0 or classes 1, 2, ...).
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="ClassNames"
                            label="Class Names"
                            command="AddClassName"
                            clean_command="ClearClassNames"
                            repeat_command="1"
                            number_of_elements_per_command="1"
                            number_of_elements="2"
                            default_values="background;foreground"
                            default_values_delimiter=";"
                            panel_visibility="advanced">
        <Documentation>
          The classes, in label order: class k+1 is the k-th name (a class named background,
          outside or other starts transparent in the Probabilistic Volume). Every class needs a
          name; it names the Forest Classifier's Probability_&lt;name&gt; array (any name works:
          characters other than A-Z, a-z, 0-9 and _ are written as _ or U and the code point).
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="ClassColors"
                            label="Class Colors"
                            command="SetClassColorValue"
                            set_number_command="SetNumberOfClassColorValues"
                            use_index="1"
                            repeat_command="1"
                            number_of_elements_per_command="1"
                            number_of_elements="0"
                            panel_visibility="advanced">
        <Documentation>
          Red, green and blue in [0, 1] per class, in class order (3 values per class). A class
          without a colour gets the Probabilistic Volume's default one. Written to the output's
          field data ClassColors; the painting panel uses them for the seeds overlay and each
          class's Probability_&lt;name&gt; lookup table.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Strokes"
                            label="Strokes"
                            command="SetStrokeValue"
                            set_number_command="SetNumberOfStrokeValues"
                            use_index="1"
                            repeat_command="1"
                            number_of_elements_per_command="1"
                            number_of_elements="0"
                            panel_visibility="advanced">
        <Documentation>
          The painted strokes as one flat list, stroke after stroke: kind (0 brush, 1 erase, 2
          region grow), class (for erase: 0 = any class, c = only class c), radius (world
          units), axis (0, 1, 2: the slice normal x, y, z; -1: a 3D stroke, a ball brush), n
          (points), then n x 3 world coordinates. A region grow has n = 1 and two more values,
          tolerance (the largest intensity difference from the start voxel, in units of the
          volume's standard deviation) and maxRadius (world units from the point; 0 = no limit);
          it grows over the 4-connected voxels of its slice (axis 0..2) or the 6-connected
          voxels of the volume (axis -1). Strokes apply in order, later ones winning; removing
          the last stroke undoes it.
        </Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="Scalars"
                            label="Scalars"
                            command="SetScalarsName"
                            number_of_elements="1"
                            default_values="">
        <SparseVRArrayListDomain name="array_list" role="data" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </SparseVRArrayListDomain>
        <Documentation>
          The point array region grows compare (one component). By default the Input's active
          point scalars, or else its first one-component point array that is not a label, seed
          or classifier array; a named array that does not fit is refused, never replaced.
          Brush and erase strokes do not read it.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="SeedArrayName"
                            label="Seed Array Name"
                            command="SetSeedArrayName"
                            number_of_elements="1"
                            default_values="Seeds"
                            panel_visibility="advanced">
        <Documentation>Name of the seed array read from the Seeds input and written.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="InputDirection"
                            command="GetInputDirection"
                            information_only="1"
                            number_of_elements="9"
                            default_values="1 0 0 0 1 0 0 0 1">
        <SimpleDoubleInformationHelper />
        <Documentation>
          The Input's direction matrix (3 × 3, row-major) when the Seed Editor last ran; the
          identity before. Read only: ParaView's data information carries no direction matrix,
          and the SparseVR Painting panel reads this to refuse painting an oblique volume (it
          picks strokes on world-axis planes); Strokes given from Python honour the direction.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="SparseVR" />
        <!-- ClassColors and Strokes are edited by the painting panel, not as lists of numbers in
             the Properties panel, which these hints keep them out of. They are not
             panel_visibility="never": ParaView's Python state and trace (smstate, smtrace) skip
             such properties, and a replayed script then had no strokes and no colours. -->
        <Property name="ClassColors" show="0" />
        <Property name="Strokes" show="0" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
