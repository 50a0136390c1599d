<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="gumVisibilitySortFilter" class="gumVisibilitySortFilter"
                 label="gum Visibility Sort Filter">
      <Documentation short_help="Reorder tetrahedra back to front for a camera (MPVO, MPVOC, MPVONC, MPVONCC)."
                     long_help="Sorts the cells of a tetrahedral mesh in visibility order for a camera and outputs them in that order, with their rank, visibility-cycle cluster and original id.">
        Computes a visibility (back-to-front) order of the tetrahedra for the camera given by
        Camera Position, Camera Focal Point and Parallel Projection (Kraus 2003, section 4.3):
        MPVO with a breadth- or depth-first topological sort, MPVOC (default: Tarjan's strongly
        connected components; visibility cycles are kept together as clusters), MPVONC and
        MPVONCC (Williams' heuristic for non-convex meshes, inexact by design), or the cell
        centroid depth sort of VTK for comparison. Signs are exact. On non-convex meshes MPVO
        and MPVOC add occlusion constraints between boundary faces, which keeps them exact.
        The output has the emitted cells in order (cells flagged in the cell array "Imaginary",
        as written by gum Convexify, are sorted but dropped) with the cell arrays gumSortRank,
        gumClusterId (-1 outside visibility cycles) and gumOriginalCellId, and field data with
        the number of cycles, their largest size, edge-on faces and the phase times. Copy the
        view's camera into the camera properties to sort for it.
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
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="MPVO (breadth-first)"/>
          <Entry value="1" text="MPVO (depth-first)"/>
          <Entry value="2" text="MPVOC (cycles as clusters)"/>
          <Entry value="3" text="MPVONC (non-convex heuristic)"/>
          <Entry value="4" text="MPVONCC (non-convex, cycles as clusters)"/>
          <Entry value="5" text="Centroid depth (VTK's approximate sort)"/>
        </EnumerationDomain>
        <Documentation>The sorting algorithm. MPVOC is exact on convex meshes, on convexified
        meshes and, with occlusion constraints, on non-convex meshes; it reports visibility
        cycles as clusters. MPVONC and MPVONCC follow the thesis's heuristic and can be wrong on
        non-convex meshes. Centroid depth is approximate everywhere.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Occlusion" command="SetOcclusion" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="Off"/>
          <Entry value="2" text="On"/>
        </EnumerationDomain>
        <Documentation>Occlusion constraints between boundary faces of cells that overlap on
        screen without sharing a face (gaps of non-convex meshes, separate pieces). Automatic
        turns them on for MPVO and MPVOC when the mesh is not convex.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="EdgeOnTolerance" command="SetEdgeOnTolerance"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="0.01"/>
        <Documentation>Faces whose plane makes an angle with the view ray whose sine is at or
        below this value give no ordering constraint. 0 (default) drops only faces seen exactly
        edge-on; a small positive value breaks spurious cycles from nearly flat geometry at the
        price of exactness for rays grazing those faces.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CameraPosition" command="SetCameraPosition"
                            number_of_elements="3" default_values="0 0 10">
        <Documentation>The eye position in world coordinates. For a perspective camera the
        order depends on it alone.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CameraFocalPoint" command="SetCameraFocalPoint"
                            number_of_elements="3" default_values="0 0 0">
        <Documentation>The focal point in world coordinates; with the position it gives the
        view direction, which is what a parallel projection's order depends on.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CameraViewUp" command="SetCameraViewUp"
                            number_of_elements="3" default_values="0 1 0">
        <Documentation>The view-up direction (kept for completeness; it does not change the
        order).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ParallelProjection" command="SetParallelProjection"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Sort for an orthographic (parallel) projection along the view direction
        instead of a perspective one from the eye position.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FrontToBack" command="SetFrontToBack" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Output the cells front to back instead of back to front.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ImaginaryArrayName" command="SetImaginaryArrayName"
                            number_of_elements="1" default_values="Imaginary">
        <Documentation>Cell array whose nonzero entries mark imaginary cells of a convexified
        mesh: they are sorted with the others and dropped from the output. Empty: none.
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="gum"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
