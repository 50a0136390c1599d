<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="gumTetrahedralize" class="gumTetrahedralize" label="gum Tetrahedralize">
      <Documentation short_help="Split 3D cells and structured grids into crack-free tetrahedra."
                     long_help="Splits hexahedra, voxels, wedges, pyramids and structured/curvilinear grids into tetrahedra whose shared faces match.">
        Splits the 3D cells of an unstructured grid (hexahedra, voxels, wedges, pyramids;
        tetrahedra pass through) or a structured, rectilinear or image grid into tetrahedra.
        Every quadrilateral shared by two cells is split the same way in both, so the result has
        no cracks. Point data is kept; cell data is copied to each tetrahedron of a cell, and
        gumOriginalCellId names the source cell. Cells of lower dimension and 3D cells of other
        types (polyhedra, quadratic cells) are dropped with a warning, blanked cells of structured
        grids silently; field data gumDroppedCells counts them and gumReorientedCells counts
        left-handed cells whose tetrahedra were flipped.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
          <DataType value="vtkStructuredGrid"/>
          <DataType value="vtkRectilinearGrid"/>
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="HexSplit" command="SetHexSplit" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Five tetrahedra (alternating)"/>
          <Entry value="1" text="Six tetrahedra (global-id rule)"/>
        </EnumerationDomain>
        <Documentation>How structured-grid cells are split: five tetrahedra in a pattern that
        alternates with the parity of the cell index (the thesis's choice, fewer cells) or six by
        the global-id rule. Unstructured hexahedra always use the global-id rule. All output
        tetrahedra are positively oriented.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="gum"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="gumCleanTetrahedra" class="gumCleanTetrahedra" label="gum Clean Tetrahedra">
      <Documentation short_help="Merge duplicate points; remove degenerate, inverted and duplicate tetrahedra."
                     long_help="Merges duplicate points and removes collapsed, degenerate, inverted and duplicate tetrahedra, with counts in field data.">
        Merges duplicate points and removes collapsed cells, degenerate cells (exactly flat, or
        with a normalised volume 6 sqrt(2) |V| / Lmax^3 at or below the tolerance), inverted
        cells and duplicate cells. The counts are stored in field data (gumMergedPoints,
        gumUnusedPoints, gumCollapsedCells, gumDegenerateCells, gumInvertedCells,
        gumDuplicateCells). The input must contain tetrahedra only.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
      </InputProperty>
      <DoubleVectorProperty name="MergeTolerance" command="SetMergeTolerance"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Points closer than this fraction of the bounding-box diagonal are
        merged; 0 merges only identical points.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DegenerateTolerance" command="SetDegenerateTolerance"
                            number_of_elements="1" default_values="1e-12">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Cells with a normalised volume (1 for a regular tetrahedron) at or below
        this are removed. The default removes only numerically flat cells; larger values remove
        slivers and leave holes.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="InvertedCells" command="SetInvertedCells" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Remove"/>
          <Entry value="1" text="Flip"/>
          <Entry value="2" text="Keep"/>
        </EnumerationDomain>
        <Documentation>What to do with negatively oriented cells.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RemoveDuplicateCells" command="SetRemoveDuplicateCells"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Remove cells on the same four points as an earlier cell.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RemoveUnusedPoints" command="SetRemoveUnusedPoints"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Remove points that no remaining cell uses.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="gum"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="gumMeshProperties" class="gumMeshProperties" label="gum Mesh Properties">
      <Documentation short_help="Gradients, boundary, convexity and components of a tetrahedral mesh."
                     long_help="Adds point and cell gradients, boundary-face counts and component ids; reports convexity and the non-convex boundary edges.">
        Adds the point array gumGradient (average of the incident cells' gradients), the cell
        arrays gumCellGradient, gumComponent (face-connected component) and gumBoundaryFaces,
        and field data gumIsConvex, gumNumberOfNonConvexEdges, gumNumberOfBoundaryFaces,
        gumNumberOfComponents, gumNumberOfFoldedFaces and more. The second output is the
        boundary surface with its non-convex edges as lines (gumNonConvexEdge = 1).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"
                          optional="1"/>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            label="Scalars">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point scalar whose gradients are computed.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ComputeGradients" command="SetComputeGradients"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Compute point and cell gradients of the selected scalars.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Mesh" index="0"/>
      <OutputPort name="Boundary" index="1"/>
      <Hints>
        <ShowInMenu category="gum"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
