<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <!-- ParaView's image-data volume representation with gum's pre-integrated volume mapper in
         place of vtkSmartVolumeMapper (Plugin/VolumePV/gumImageVolumeRepresentation). -->
    <RepresentationProxy name="gumImageVolumeRepresentation"
                         class="gumImageVolumeRepresentation"
                         processes="client|renderserver|dataserver"
                         si_class="vtkSIProxy"
                         base_proxygroup="representations"
                         base_proxyname="UniformGridVolumeRepresentation">
      <Documentation
          short_help="Volume rendering of image data with gum's pre-integrated ray casting.">
        Image data rendered by gum's pre-integrated GPU ray caster (Kraus 2003, section 5.1):
        every pair of consecutive samples along a ray is integrated exactly from the
        piecewise-linear transfer function, so narrow transfer-function features are not lost
        between samples, at the sample distance ParaView's own mapper uses. Transparent blocks
        are skipped and rays stop once opaque. The transfer function, the colour array and the
        scalar opacity unit distance are those of the Volume representation; point scalars
        only.
      </Documentation>
      <IntVectorProperty name="gumMode"
                         label="gum Mode"
                         command="SetGumMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Exact" />
          <Entry value="1" text="Fast 2D" />
          <Entry value="2" text="Hybrid" />
        </EnumerationDomain>
        <Documentation>How each pair of samples is integrated. Exact (default): across the
        transfer function's control points in the shader, any feature width. Fast 2D: from a
        2D pre-integration table of the sample distance (gum Table Size entries per scalar
        axis): faster for transfer functions with many control points, limited by the table's
        resolution. Hybrid: every step from the transfer function's integral functions and the
        trilinear field's exact cubic only in the voxel cells that hold a node of the transfer
        function: Exact's accuracy on narrow features at a fraction of its cost.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="gumSampleDistanceMode"
                         label="gum Sample Distance Mode"
                         command="SetGumSampleDistanceMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic" />
          <Entry value="1" text="Voxels" />
          <Entry value="2" text="World" />
        </EnumerationDomain>
        <Documentation>Automatic (default): the step ParaView's GPU ray caster takes, the
        smallest voxel spacing in world coordinates. Voxels: gum Sample Distance in voxels of
        the finest axis (1 = one voxel). World: gum Sample Distance in world units.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="gumSampleDistance"
                            label="gum Sample Distance"
                            command="SetGumSampleDistance"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="1e-6" max="1e6" />
        <Documentation>The step for the Voxels and World modes.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="gumOpacityMapping"
                         label="gum Opacity Mapping"
                         command="SetGumOpacityMapping"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Transmittance" />
          <Entry value="1" text="Linear attenuation" />
        </EnumerationDomain>
        <Documentation>How the scalar opacity o with unit distance u becomes an extinction:
        Transmittance (default), -ln(1 - o) / u, what ParaView's image-data volume mappers do;
        Linear attenuation, o / u, what its unstructured-grid mappers do.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="gumTableSize"
                         label="gum Table Size"
                         command="SetGumTableSize"
                         number_of_elements="1"
                         default_values="256">
        <IntRangeDomain name="range" min="2" max="4096" />
        <Documentation>Fast 2D: entries of the table per scalar axis.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="gumEarlyTerminationOpacity"
                            label="gum Early Termination Opacity"
                            command="SetGumEarlyTerminationOpacity"
                            number_of_elements="1"
                            default_values="0.998">
        <DoubleRangeDomain name="range" min="0.001" max="1" />
        <Documentation>A ray stops once its opacity reaches this (0.998: what is left adds at
        most 0.51/255 to a pixel); 1 never stops early.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="gumExactCells"
                         label="gum Exact Cells"
                         command="SetGumExactCells"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Exact: integrate the trilinear field's cubic inside the voxel cells whose
        range holds a node of the transfer function (narrow features on curved fields within
        0.5/255); off: one pair per step (faster, the chord's error).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="gumIsoValues"
                            label="gum Iso Values"
                            command="SetGumIsoValue"
                            set_number_command="SetGumNumberOfIsoValues"
                            number_of_elements="0"
                            number_of_elements_per_command="1"
                            repeat_command="1"
                            use_index="1">
        <Documentation>Isosurfaces through pre-integration, in the colour transfer
        function's colour at their value, opaque; flat, or lit with Shade on (the view's lights,
        the representation's Ambient, Diffuse, Specular and Specular Power; the gradient of
        the trilinear field at the exact crossing).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="gumIsoSurfacesOnly"
                         label="gum Iso Surfaces Only"
                         command="SetGumIsoSurfacesOnly"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Draw the isosurfaces only, without the volume.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="gumLastExactCellBlocks"
                         command="GetGumLastExactCellBlocks"
                         information_only="1"
                         number_of_elements="1"
                         default_values="0" />
      <IntVectorProperty name="gumEmptySpaceSkipping"
                         label="gum Empty Space Skipping"
                         command="SetGumEmptySpaceSkipping"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Skip blocks of 8 x 8 x 8 cells whose scalar range is transparent under
        the transfer function; the image is the same.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="gumTextureMode"
                         label="gum Texture Mode"
                         command="SetGumTextureMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Full" />
          <Entry value="1" text="Adaptive" />
        </EnumerationDomain>
        <Documentation>Full (default): the whole volume in one texture, 8- and 16-bit
        integers in their own size (1 or 2 bytes per voxel), other types as float (4 bytes); a
        volume larger than the GPU's 3D texture limit is drawn adaptively instead (lossless
        where that fits, else at gum Adaptive Error Bound, with a warning). Adaptive: an
        adaptive volume texture (Kraus 2003, section 5.3): every block at the coarsest
        resolution that keeps gum Adaptive Error Bound, empty blocks shared, for volumes that do
        not fit the GPU at full resolution. Built again only when the data or its settings
        change; volumes with NaN voxels need Full.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="gumAdaptiveErrorBound"
                            label="gum Adaptive Error Bound"
                            command="SetGumAdaptiveErrorBound"
                            number_of_elements="1"
                            default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Adaptive: the largest difference of the texture from the data at any
        point, as a fraction of the scalar range (0.01 = 1 %); 0 keeps full resolution where
        the data are not constant.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="gumAdaptiveBlockSize"
                         label="gum Adaptive Block Size"
                         command="SetGumAdaptiveBlockSize"
                         number_of_elements="1"
                         default_values="9">
        <EnumerationDomain name="enum">
          <Entry value="5" text="5" />
          <Entry value="9" text="9" />
          <Entry value="17" text="17" />
          <Entry value="33" text="33" />
          <Entry value="65" text="65" />
        </EnumerationDomain>
        <Documentation>Adaptive: points per block edge (shared face included). Smaller blocks
        follow the data more closely, larger ones cost less index.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="gumUseAdaptiveEmptyRange"
                         label="gum Use Adaptive Empty Range"
                         command="SetGumUseAdaptiveEmptyRange"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Adaptive: blocks whose values all lie in gum Adaptive Empty Range
        share one empty block.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="gumAdaptiveEmptyRange"
                            label="gum Adaptive Empty Range"
                            command="SetGumAdaptiveEmptyRange"
                            number_of_elements="2"
                            default_values="0 0">
        <Documentation>Adaptive: the closed scalar range of empty voxels.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="gumAdaptiveEmptyFromTransferFunction"
                         label="gum Adaptive Empty From Transfer Function"
                         command="SetGumAdaptiveEmptyFromTransferFunction"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Adaptive: voxels transparent under the transfer function are empty too;
        the texture is then rebuilt when the transparent ranges change.</Documentation>
      </IntVectorProperty>
      <!-- read back from this process's C++ object (tests) -->
      <IntVectorProperty name="gumLastRays"
                         command="GetGumLastRays"
                         information_only="1"
                         number_of_elements="1"
                         default_values="0" />
      <IntVectorProperty name="gumNumberOfTextureUploads"
                         command="GetGumNumberOfTextureUploads"
                         information_only="1"
                         number_of_elements="1"
                         default_values="0" />
      <DoubleVectorProperty name="gumLastSampleDistance"
                            command="GetGumLastSampleDistance"
                            information_only="1"
                            number_of_elements="1"
                            default_values="0" />
      <DoubleVectorProperty name="gumTextureMemoryBytes"
                            command="GetGumTextureMemoryBytes"
                            information_only="1"
                            number_of_elements="1"
                            default_values="0" />
      <DoubleVectorProperty name="gumFullTextureMemoryBytes"
                            command="GetGumFullTextureMemoryBytes"
                            information_only="1"
                            number_of_elements="1"
                            default_values="0" />
      <DoubleVectorProperty name="gumAdaptiveErrorReached"
                            command="GetGumAdaptiveErrorReached"
                            information_only="1"
                            number_of_elements="1"
                            default_values="0" />
      <IntVectorProperty name="gumNumberOfAdaptiveBuilds"
                         command="GetGumNumberOfAdaptiveBuilds"
                         information_only="1"
                         number_of_elements="1"
                         default_values="0" />
      <!-- End of gumImageVolumeRepresentation -->
    </RepresentationProxy>

    <!-- "gum Volume" in the Representation list of every image-data display -->
    <Extension name="UniformGridRepresentation">
      <RepresentationType subproxy="gumImageVolumeRepresentation" text="gum Volume" />
      <SubProxy>
        <Proxy name="gumImageVolumeRepresentation"
               proxygroup="representations"
               proxyname="gumImageVolumeRepresentation" />
        <!-- colour array, lookup table, ... -->
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
        </ShareProperties>
        <!-- scalar opacity function, unit distance, ... -->
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="gum Volume (image data)">
            <Property name="gumMode" />
            <Property name="gumSampleDistanceMode" />
            <Property name="gumSampleDistance" />
            <Property name="gumOpacityMapping" />
            <Property name="gumTableSize" panel_visibility="advanced" />
            <Property name="gumEarlyTerminationOpacity" panel_visibility="advanced" />
            <Property name="gumEmptySpaceSkipping" panel_visibility="advanced" />
            <Property name="gumExactCells" panel_visibility="advanced" />
            <Property name="gumIsoValues" />
            <Property name="gumIsoSurfacesOnly" />
            <Property name="gumLastExactCellBlocks" panel_visibility="never" />
            <Property name="gumTextureMode" />
            <Property name="gumAdaptiveErrorBound" />
            <Property name="gumAdaptiveBlockSize" panel_visibility="advanced" />
            <Property name="gumUseAdaptiveEmptyRange" panel_visibility="advanced" />
            <Property name="gumAdaptiveEmptyRange" panel_visibility="advanced" />
            <Property name="gumAdaptiveEmptyFromTransferFunction" panel_visibility="advanced" />
            <Property name="gumTextureMemoryBytes" panel_visibility="never" />
            <Property name="gumFullTextureMemoryBytes" panel_visibility="never" />
            <Property name="gumAdaptiveErrorReached" panel_visibility="never" />
            <Property name="gumNumberOfAdaptiveBuilds" panel_visibility="never" />
            <Property name="gumLastRays" panel_visibility="never" />
            <Property name="gumNumberOfTextureUploads" panel_visibility="never" />
            <Property name="gumLastSampleDistance" panel_visibility="never" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator"
                                       mode="visibility"
                                       property="Representation"
                                       value="gum Volume" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
