<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <!-- ParaView's unstructured-grid volume representation with gum's mapper added (and made
         the default). si_class is the stock one: it registers VTK's mappers ("Projected
         tetra", "Z sweep", "Bunyk ray cast", "Resample To Image") from the inherited
         subproxies. -->
    <RepresentationProxy name="gumUnstructuredGridVolumeRepresentation"
                         class="gumUnstructuredGridVolumeRepresentation"
                         processes="client|renderserver|dataserver"
                         si_class="vtkSIUnstructuredGridVolumeRepresentationProxy"
                         base_proxygroup="representations"
                         base_proxyname="UnstructuredGridVolumeRepresentation">
      <Documentation
          short_help="Volume rendering of tetrahedra with gum's pre-integrated projection.">
        The unstructured-grid volume representation with gum's pre-integrated projected
        tetrahedra mapper (Kraus 2003, sections 3.1 and 4.4) as its volume mapper: the colour
        and opacity of every ray segment through a tetrahedron are integrated exactly from the
        transfer function (no per-vertex 8-bit colours), cells are sorted exactly (MPVOC), also
        in non-convex and cyclic meshes, and isosurfaces come at no extra cost. The transfer
        function, the colour array and the scalar opacity unit distance are those of the Volume
        representation.
      </Documentation>
      <!-- replaces the inherited SelectMapper; override="1" is required (without it ParaView
           5.11 crashes in vtkSIProxyDefinitionManager::MergeProxyDefinition) -->
      <StringVectorProperty name="SelectMapper"
                            override="1"
                            command="SetActiveVolumeMapper"
                            default_values="gum pre-integrated"
                            number_of_elements="1">
        <StringListDomain name="list">
          <String value="gum pre-integrated" />
          <String value="gum ray cast" />
          <String value="Projected tetra" />
          <String value="Z sweep" />
          <String value="Bunyk ray cast" />
          <String value="Resample To Image" />
        </StringListDomain>
        <Documentation>The volume mapper. "gum pre-integrated" is gum's; "gum ray cast" is
        gum's GPU ray casting in the tetrahedral mesh (thesis section 3.3: no sort, each ray
        walks cell to cell; the table sizes apply to it, the mode, isosurface and LOD options
        do not); the others are ParaView's own (as in the Volume representation).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="gumMode"
                         label="gum Mode"
                         command="SetMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Exact per-fragment" />
          <Entry value="1" text="Thesis PT" />
          <Entry value="2" text="Fast 2D" />
        </EnumerationDomain>
        <Documentation>How each ray segment is integrated. Exact per-fragment (default): every
        pixel computes where its ray enters and leaves the tetrahedron, so the front and back
        scalars and the length are exact in orthographic and perspective views, and looks them
        up in the 3D pre-integration table. Thesis PT: Shirley-Tuchman decomposition with the
        values at the thick vertex interpolated over the triangles and the 3D table (thesis
        Eq. 3.1). Fast 2D: the 2D table with the opacity linear in the length (Eq. 3.2), for
        slow hardware or tight budgets.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="gumOpacityMapping"
                         label="gum Opacity Mapping"
                         command="SetOpacityMapping"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Linear attenuation" />
          <Entry value="0" text="Transmittance" />
        </EnumerationDomain>
        <Documentation>How the opacity transfer function o and the Scalar Opacity Unit Distance
        u become the extinction tau of the volume (both gum mappers). Linear attenuation
        (default): tau = o / u, o is an attenuation per unit distance, as in ParaView's own
        Volume representation of an unstructured grid, so gum Volume shows the same volume for
        the same colour map. Transmittance: tau = -ln(1 - o) / u, o is the opacity of a slab of
        thickness u (what ParaView's ray casters of image data apply per sample): a denser
        picture for the same map, the same for small opacities.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="gumTableSize"
                         label="gum Table Size"
                         command="SetTableSize"
                         number_of_elements="1"
                         default_values="128">
        <IntRangeDomain name="range" min="2" max="1024" />
        <Documentation>Number of front and of back scalar entries of the pre-integration table
        (s_f, s_b). Larger tables resolve narrower transfer-function features at the cost of
        memory and table build time.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="gumLengthTableSize"
                         label="gum Length Table Size"
                         command="SetLengthTableSize"
                         number_of_elements="1"
                         default_values="64">
        <IntRangeDomain name="range" min="2" max="1024" />
        <Documentation>Number of segment-length entries of the 3D table (l).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="gumIsoValues"
                            label="gum Isosurfaces"
                            command="SetIsoValue"
                            set_number_command="SetNumberOfIsoValues"
                            number_of_elements="0"
                            number_of_elements_per_command="1"
                            repeat_command="1"
                            use_index="1">
        <DoubleRangeDomain name="range" />
        <Documentation>Scalar values of opaque isosurfaces drawn with the volume through the
        pre-integration table (thesis section 3.1: any number at the cost of none, exactly
        mixed with the semi-transparent volume). Their colours come from the colour
        map.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="gumIsoSurfacesOnly"
                         label="gum Isosurfaces Only"
                         command="SetIsoSurfacesOnly"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Draw only the isosurfaces, without the volume between
        them.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="gumIsoSurfaceShading"
                         label="gum Isosurface Shading"
                         command="SetIsoSurfaceShading"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Flat" />
          <Entry value="1" text="Smooth" />
          <Entry value="2" text="Table" />
        </EnumerationDomain>
        <Documentation>Flat: each isosurface in its colour, unlit, at the exact ray-isosurface
        crossing (Exact and Fast 2D modes, up to 16 isovalues; otherwise as Table). Smooth: the
        same crossings lit with a headlight, normals from per-vertex gradients, coefficients
        from the volume property's Ambient, Diffuse, Specular and Specular Power (otherwise
        flat from the table, with a warning). Table: unlit, from the pre-integrated isosurface
        table: one lookup for any number of isosurfaces, faint cracks at cell
        faces.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="gumSortMethod"
                         label="gum Sort Method"
                         command="SetSortMethod"
                         number_of_elements="1"
                         default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="Automatic" />
          <Entry value="0" text="MPVO (breadth-first)" />
          <Entry value="1" text="MPVO (depth-first)" />
          <Entry value="2" text="MPVOC (cycles as clusters)" />
          <Entry value="3" text="MPVONC (non-convex heuristic)" />
          <Entry value="4" text="MPVONCC (non-convex, cycles as clusters)" />
          <Entry value="5" text="Centroid depth (approximate)" />
        </EnumerationDomain>
        <Documentation>The visibility sort of the cells. Automatic (default): MPVOC, which is
        exact on convex and convexified meshes and, with the occlusion constraints gum adds on
        non-convex ones, there too; visibility cycles are composited as clusters (thesis
        Eq. 4.1). MPVONC / MPVONCC are the thesis's faster heuristics for non-convex meshes;
        centroid depth is VTK's approximate order.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="gumLODBudget"
                            label="gum LOD Budget (ms)"
                            command="SetLODBudget"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Frame-time budget in milliseconds while the camera moves: above it the
        mapper draws a cheaper frame (fewer cells or a smaller table; the ray caster: fewer
        cells per ray, the front of the volume) and refines once the camera stops. 0 (default)
        always draws the full frame.</Documentation>
      </DoubleVectorProperty>
      <!-- read back from this process's C++ object (tests) -->
      <IntVectorProperty name="gumLastDrawnCells"
                         command="GetGumLastDrawnCells"
                         information_only="1"
                         number_of_elements="1"
                         default_values="0" />
      <IntVectorProperty name="gumNumberOfTableBuilds"
                         command="GetGumNumberOfTableBuilds"
                         information_only="1"
                         number_of_elements="1"
                         default_values="0" />
      <!-- End of gumUnstructuredGridVolumeRepresentation -->
    </RepresentationProxy>

    <!-- "gum Volume" in the Representation list of every unstructured-grid display -->
    <Extension name="UnstructuredGridRepresentation">
      <RepresentationType subproxy="gumVolumeRepresentation" text="gum Volume" />
      <SubProxy>
        <Proxy name="gumVolumeRepresentation"
               proxygroup="representations"
               proxyname="gumUnstructuredGridVolumeRepresentation" />
        <!-- colour array, lookup table, ... -->
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
        </ShareProperties>
        <!-- scalar opacity function, unit distance, ... -->
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
          <Exception name="SelectMapper" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="gum Volume">
            <Property name="gumMode" />
            <!-- the gum representation's own mapper choice ("SelectMapper" of the display is
                 the stock Volume representation's) -->
            <Property name="SelectMapper" exposed_name="gumMapper" />
            <Property name="gumOpacityMapping" />
            <Property name="gumTableSize" panel_visibility="advanced" />
            <Property name="gumLengthTableSize" panel_visibility="advanced" />
            <Property name="gumIsoValues" />
            <Property name="gumIsoSurfacesOnly" />
            <Property name="gumIsoSurfaceShading" />
            <Property name="gumSortMethod" panel_visibility="advanced" />
            <Property name="gumLODBudget" panel_visibility="advanced" />
            <Property name="gumLastDrawnCells" panel_visibility="never" />
            <Property name="gumNumberOfTableBuilds" panel_visibility="never" />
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
