<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <!-- The volume part; its client-side class (from the element name) gives each class a lookup
         table. It inherits the Volume representation's properties (lighting, unit distance,
         blend mode, cropping), which the parent shares with it. -->
    <ProbabilisticVolumeRepresentationProxy name="ProbabilisticVolumeRepresentation"
                                            class="vtkProbabilisticVolumeRepresentation"
                                            processes="client|renderserver|dataserver"
                                            si_class="vtkSIProxy"
                                            base_proxygroup="representations"
                                            base_proxyname="UniformGridVolumeRepresentation">
      <Documentation
        short_help="Volume rendering of class probabilities with one 1D transfer function per class."
        long_help="Renders the Probability_&lt;class&gt; arrays of a classified volume, each class through its own colour and opacity curve over its probability.">
        For each class n, its lookup table gives TableColor(n, p) and its opacity function
        TableAlpha(n, p) over the class probability p in [0, 1]; each voxel gets colour
        = sum_n TableColor(n, p_n) p_n and opacity = sum_n TableAlpha(n, p_n) p_n (Eq. 8-9 of
        Hierarchical CSC and probabilistic volume rendering), then rays composite front to back
        with optional shading. The transfer function of a class is ParaView's lookup table of its
        probability array: colour by that array to edit it in the Color Map Editor (x axis = the
        probability); it is saved in state files. Defaults: a constant distinct colour per class
        and a linear opacity ramp, a background class fully transparent. The composition is
        redone at render time whenever a transfer function, an option or the data changes.
      </Documentation>
      <StringVectorProperty name="ProbabilityArrays"
                            label="Probability Arrays"
                            command="AddProbabilityArray"
                            clean_command="ClearProbabilityArrays"
                            repeat_command="1"
                            number_of_elements_per_command="1">
        <ProbabilityArrayListDomain name="array_list" input_domain_name="input_array_any">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ProbabilityArrayListDomain>
        <Documentation>
          The classes to show: point arrays named Probability_&lt;class&gt; (as the Forest
          Classifier writes them; field data LabelNames pairs each class with its array by the
          same rule, so classes keep their names, order and ClassColors). Default: all of them; a class that appears later is added. An
          unchecked class contributes neither colour nor opacity; with none checked nothing is
          shown. Float arrays and the Forest Classifier's 8-bit ones (ProbabilityPrecision 8-bit:
          unsigned char with VALUE_SCALE 1/255, value v meaning v/255) are composed in place,
          the latter exactly as the floats v/255; the check that a voxel's probabilities sum to
          1 then allows 0.5/255 more per 8-bit array.
        </Documentation>
      </StringVectorProperty>
      <ProxyProperty name="ClassLookupTables"
                     command="AddClassLookupTable"
                     clean_command="RemoveAllClassLookupTables"
                     repeatable="1"
                     panel_visibility="never">
        <ProxyGroupDomain name="groups">
          <Group name="lookup_tables" />
        </ProxyGroupDomain>
        <Documentation>
          One lookup table per class (with its scalar opacity function), the i-th for the i-th of
          ClassLookupTableArrays. Set by the representation to ParaView's lookup table of each
          probability array when it first sees the class.
        </Documentation>
      </ProxyProperty>
      <StringVectorProperty name="ClassLookupTableArrays"
                            command="AddClassLookupTableArray"
                            clean_command="ClearClassLookupTableArrays"
                            repeat_command="1"
                            number_of_elements_per_command="1"
                            panel_visibility="never">
        <Documentation>
          The probability array each entry of ClassLookupTables belongs to.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ClassDefaults"
                            repeat_command="1"
                            number_of_elements_per_command="1"
                            is_internal="1"
                            panel_visibility="never">
        <Documentation>
          Filled by the client from the data server: per class in label order, six strings
          (probability array, class name, default red, green, blue, default maximum opacity).
          Read by the Python helper sparsevr_volume to reset transfer functions.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="UncertaintyDisplay"
                         label="Uncertainty Display"
                         command="SetUncertaintyDisplay"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Off" />
          <Entry value="1" text="Fade" />
          <Entry value="2" text="Desaturate" />
        </EnumerationDomain>
        <Documentation>
          Shows where the classifier hesitates (where the next stroke is needed). Fade: opacity is
          multiplied by 1 - s u, so uncertain voxels turn transparent. Desaturate: the colour
          moves towards grey by s u. u is the voxel's uncertainty (the Uncertainty array,
          1 - (p_first - p_second)) and s the Uncertainty Strength.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="UncertaintyStrength"
                            label="Uncertainty Strength"
                            command="SetUncertaintyStrength"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          How strongly Uncertainty Display acts, from 0 (not at all) to 1 (a voxel with
          uncertainty 1 turns fully transparent or fully grey).
        </Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="UncertaintyArray"
                            label="Uncertainty Array"
                            command="SetUncertaintyArrayName"
                            number_of_elements="1"
                            default_values="Uncertainty"
                            panel_visibility="advanced">
        <Documentation>
          Point array holding each voxel's uncertainty in [0, 1] (the Forest Classifier's
          Uncertainty). When the input has no such array, 1 - (p_first - p_second) over the shown
          classes is used (with a warning when the name is not the default). Values outside
          [0, 1] are taken as 0 (below 0, NaN) or 1 (above 1), with a warning naming how many.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="OpacityWeightedColor"
                         label="Opacity Weighted Color"
                         command="SetOpacityWeightedColor"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Off (default): colour exactly as the paper's Eq. 8, so where a class is uncertain its
          colour mixes with those of the other classes, transparent ones included. On: each
          class's colour is also weighted by its opacity, colour = sum TableColor TableAlpha p /
          sum TableAlpha p, so invisible classes (the background) do not tint the others.
        </Documentation>
      </IntVectorProperty>
      <!-- The Volume representation's Shade and ScalarOpacityUnitDistance, which the GUI panel
           shows only for "Volume": the client-side proxy keeps these two in step with them both
           ways, so display.Shade and display.Shading are the same setting. No command: the
           shared Shade / ScalarOpacityUnitDistance reach the VTK object. -->
      <IntVectorProperty name="Shading"
                         label="Shading"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Lights the volume (Phong shading on the gradient of the composed opacity). The same
          setting as the Volume representation's Shade.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="OpacityUnitDistance"
                            label="Opacity Unit Distance"
                            number_of_elements="1"
                            default_values="1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          The thickness (in world units, positive and finite) over which a voxel's composed
          opacity applies; larger values make the volume more transparent. The same setting as the Volume
          representation's Scalar Opacity Unit Distance, which ParaView sets from the voxel size.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Opacity"
                            command="SetOpacity"
                            number_of_elements="1"
                            default_values="1"
                            panel_visibility="never">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Scales the composed opacity of every voxel. Not shown in this group: it is the
          display's Styling &gt; Opacity, which the representation shares.
        </Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="EditClass"
                            label="Edit Class"
                            number_of_elements="1"
                            default_values=""
                            panel_widget="sparsevr_class_picker">
        <Documentation>
          Choose a class by name to edit its colour and opacity curves (over its probability) in
          the Color Map Editor: the display is coloured by the class's Probability_&lt;class&gt;
          array, whose lookup table is that class's transfer function.
        </Documentation>
      </StringVectorProperty>
      <!-- End of ProbabilisticVolumeRepresentation -->
    </ProbabilisticVolumeRepresentationProxy>

    <Extension name="UniformGridRepresentation">
      <Documentation>
        Adds "Probabilistic Volume" to the representation types of image data, next to Volume.
      </Documentation>
      <RepresentationType subproxy="ProbabilisticVolumeRepresentation"
                          text="Probabilistic Volume" />
      <!-- The class lookup tables again, on the representation itself: ParaView's Python state
           (smstate) saves the transfer functions of the proxies a representation refers to
           through its own properties, and those of a subproxy are not its own. Without this the
           .py state kept only the coloured-by class's colour and opacity. No command and a
           plain vtkSIProperty: nothing is sent to the server. -->
      <ProxyProperty name="ProbabilisticClassLookupTables"
                     si_class="vtkSIProperty"
                     repeatable="1"
                     panel_visibility="never">
        <ProxyGroupDomain name="groups">
          <Group name="lookup_tables" />
        </ProxyGroupDomain>
        <Documentation>
          Every class's lookup table (the same as Class Lookup Tables), so that Python state
          files restore each class's colour and opacity curves. Kept by the representation.
        </Documentation>
      </ProxyProperty>
      <SubProxy>
        <Proxy name="ProbabilisticVolumeRepresentation"
               proxygroup="representations"
               proxyname="ProbabilisticVolumeRepresentation" />
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
        </ShareProperties>
        <!-- Shade, ScalarOpacityUnitDistance, BlendMode, ... are the Volume representation's. -->
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Probabilistic Volume">
            <Property name="EditClass" />
            <Property name="ProbabilityArrays" />
            <Property name="UncertaintyDisplay" />
            <Property name="UncertaintyStrength" />
            <Property name="UncertaintyArray" />
            <Property name="OpacityWeightedColor" />
            <Property name="Shading" />
            <Property name="OpacityUnitDistance" />
            <Property name="ClassLookupTables" />
            <Property name="ClassLookupTableArrays" />
            <Property name="ClassDefaults" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator"
                                       mode="visibility"
                                       property="Representation"
                                       value="Probabilistic Volume" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
