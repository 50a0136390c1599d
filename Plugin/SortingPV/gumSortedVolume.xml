<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <!-- ParaView's unstructured-grid volume representation plus VTK's projected tetrahedra
         mapper with gum's exact visibility sort (the si_class registers the stock mappers). -->
    <RepresentationProxy name="gumSortedVolumeRepresentation"
                         class="gumSortedVolumeRepresentation"
                         processes="client|renderserver|dataserver"
                         si_class="vtkSIUnstructuredGridVolumeRepresentationProxy"
                         base_proxygroup="representations"
                         base_proxyname="UnstructuredGridVolumeRepresentation">
      <Documentation>
        Volume rendering of tetrahedra with VTK's projected tetrahedra mapper, in the order
        computed by gum's visibility sort (MPVOC by default: exact on convex, convexified and,
        with occlusion constraints, non-convex meshes; visibility cycles are reported) instead
        of the approximate cell-centre depth sort. The order is recomputed only when the
        viewpoint or the mesh changes.
      </Documentation>
      <!-- override="1" is required: without it ParaView 5.11 crashes in MergeProxyDefinition -->
      <StringVectorProperty name="SelectMapper" override="1" command="SetActiveVolumeMapper"
                            default_values="Projected tetra (gum sort)" number_of_elements="1">
        <StringListDomain name="list">
          <String value="Projected tetra (gum sort)"/>
          <String value="Projected tetra"/>
          <String value="Z sweep"/>
          <String value="Bunyk ray cast"/>
          <String value="Resample To Image"/>
        </StringListDomain>
        <Documentation>The volume mapper; "Projected tetra (gum sort)" is VTK's projected
        tetrahedra mapper with gum's visibility sort.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="GumSortMethod" command="SetSortMethod" number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="MPVO (breadth-first)"/>
          <Entry value="1" text="MPVO (depth-first)"/>
          <Entry value="2" text="MPVOC (cycles as clusters)"/>
          <Entry value="3" text="MPVONC (non-convex heuristic)"/>
          <Entry value="4" text="MPVONCC (non-convex, cycles as clusters)"/>
          <Entry value="5" text="Centroid depth (VTK's approximate sort)"/>
        </EnumerationDomain>
        <Documentation>The visibility sort (see gum Visibility Sort Filter).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GumOcclusion" command="SetOcclusion" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="Off"/>
          <Entry value="2" text="On"/>
        </EnumerationDomain>
        <Documentation>Occlusion constraints between boundary faces of cells that overlap on
        screen without sharing a face; Automatic: on for MPVO and MPVOC on non-convex
        meshes.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GumSkipTransparentCells" command="SetSkipTransparentCells"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Do not draw cells whose whole scalar range is fully transparent under
        the opacity transfer function (colouring by a point array).</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="GumNumberOfSorts" command="GetNumberOfSorts"
                            information_only="1" number_of_elements="1" default_values="0">
        <Documentation>Sorts computed so far (a re-render with an unchanged viewpoint
        computes none).</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="GumNumberOfTraversals" command="GetNumberOfTraversals"
                            information_only="1" number_of_elements="1" default_values="0"/>
      <IdTypeVectorProperty name="GumNumberOfCycles" command="GetNumberOfCycles"
                            information_only="1" number_of_elements="1" default_values="0"/>
      <IdTypeVectorProperty name="GumNumberOfCellsReturned" command="GetNumberOfCellsReturned"
                            information_only="1" number_of_elements="1" default_values="0"/>
    </RepresentationProxy>

    <!-- "Volume (gum exact sort)" in the Representation list of every unstructured grid -->
    <Extension name="UnstructuredGridRepresentation">
      <RepresentationType subproxy="gumSortedVolumeRepresentation"
                          text="Volume (gum exact sort)"/>
      <SubProxy>
        <Proxy name="gumSortedVolumeRepresentation" proxygroup="representations"
               proxyname="gumSortedVolumeRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
        </ShareProperties>
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
          <Exception name="SelectMapper"/>
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="gum Visibility Sort">
            <Property name="GumSortMethod"/>
            <Property name="GumOcclusion" panel_visibility="advanced"/>
            <Property name="GumSkipTransparentCells" panel_visibility="advanced"/>
            <Property name="GumNumberOfSorts" panel_visibility="never"/>
            <Property name="GumNumberOfTraversals" panel_visibility="never"/>
            <Property name="GumNumberOfCycles" panel_visibility="never"/>
            <Property name="GumNumberOfCellsReturned" panel_visibility="never"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation"
                                       value="Volume (gum exact sort)"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
