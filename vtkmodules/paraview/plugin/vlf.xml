<ServerManagerConfiguration>
  <!-- vlf's readers and filters in ParaView (docs/ARCHITECTURE.md, "ParaView").
       The field itself (vtkDataObject) is an output port that the
       render view cannot show: ParaView draws the element mesh beside it, and
       the probe, slice, energy and dynamic object take the field port. -->
  <ProxyGroup name="sources">
    <SourceProxy class="vtkVLFSceneReader" label="VLF Scene Reader" name="VLFSceneReader">
      <Documentation short_help="A vlf scene: OBJ with its MTL, or VTK XML PolyData.">
        Reads a scene for vlf: triangles with the cell arrays reflectance, emission and material.
      </Documentation>
      <StringVectorProperty animateable="0" command="SetFileName" name="FileName" number_of_elements="1">
        <FileListDomain name="files" />
        <Documentation>The scene file (.obj with its .mtl, or .vtp).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty command="SetRequireEmitter" default_values="0" name="RequireEmitter" number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Refuse a scene without an emitter.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="obj vtp" file_description="vlf scene" />
      </Hints>
    </SourceProxy>

    <SourceProxy class="vtkLightFieldReader" label="VLF Field Reader" name="VLFFieldReader">
      <Documentation short_help="A light field file written by vlf build (.vdb).">
        Reads a light field and rebuilds its element mesh from the scene it was built for:
        SceneFileName, or the .obj or .vtp file of the field's own name beside it.
        Port 0 is the element mesh with its radiance (shown), port 1 the field for the diagnostics.
      </Documentation>
      <OutputPort index="0" name="Elements" />
      <OutputPort index="1" name="Field" />
      <StringVectorProperty animateable="0" command="SetFileName" name="FileName" number_of_elements="1">
        <FileListDomain name="files" />
        <Documentation>The field file (.vdb).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty animateable="0" command="SetSceneFileName" default_values="" name="SceneFileName"
        number_of_elements="1" panel_visibility="advanced">
        <FileListDomain name="files" />
        <Documentation>The scene the field was built for; empty for the .obj or .vtp beside the field.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="vdb" file_description="vlf light field" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy class="vtkLightFieldBuilder" label="VLF Field Builder" name="VLFFieldBuilder">
      <Documentation short_help="Builds the light field of a scene.">
        Builds the view-independent light field of a vlf scene: port 0 the element mesh with its
        radiance, port 1 the field. A quality preset; each explicit parameter left at 0 (or -1)
        takes the preset's value.
      </Documentation>
      <OutputPort index="0" name="Elements" />
      <OutputPort index="1" name="Field" />
      <InputProperty command="SetInputConnection" name="Input">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The scene, as the VLF Scene Reader makes it.</Documentation>
      </InputProperty>
      <IntVectorProperty command="SetQuality" default_values="1" name="Quality" number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry text="Draft" value="0" />
          <Entry text="Default" value="1" />
          <Entry text="High" value="2" />
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty command="SetDirections" default_values="0" name="Directions" number_of_elements="1">
        <IntRangeDomain min="0" name="range" />
        <Documentation>Number of directions (12 nside^2); 0 for the preset's.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetResolution" default_values="0" name="Resolution" number_of_elements="1">
        <IntRangeDomain min="0" name="range" />
        <Documentation>Rays per side of each subfield; 0 for the preset's.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetElementSize" default_values="0" name="ElementSize" number_of_elements="1">
        <DoubleRangeDomain min="0" name="range" />
        <Documentation>Element size in scene units; 0 for the preset's.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetTolerance" default_values="0" name="Tolerance" number_of_elements="1">
        <DoubleRangeDomain max="1" min="0" name="range" />
        <Documentation>Stop when the residual power is below this fraction of the emitted; 0 for the preset's.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetDirectSamples" default_values="-1" name="DirectSamples" number_of_elements="1">
        <IntRangeDomain min="-1" name="range" />
        <Documentation>Shadow rays per element side for the direct light; 0 carries it in the field; -1 for the preset's.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="VLF" />
      </Hints>
    </SourceProxy>

    <SourceProxy class="vtkLightFieldProbe" label="VLF Probe" name="VLFProbe">
      <Documentation short_help="The radiance arriving at a point from every direction.">
        Port 0: the directions as a sphere of Radius around Point, with incoming_radiance;
        port 1: the same as a latitude-longitude image.
      </Documentation>
      <OutputPort index="0" name="Sphere" />
      <OutputPort index="1" name="LatLong" />
      <InputProperty command="SetInputConnection" name="Input">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataObject" />
        </DataTypeDomain>
        <Documentation>The field (port Field of a reader or builder).</Documentation>
      </InputProperty>
      <DoubleVectorProperty command="SetPoint" default_values="0 0 0" name="Point" number_of_elements="3">
        <DoubleRangeDomain name="range" />
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetRadius" default_values="1" name="Radius" number_of_elements="1">
        <DoubleRangeDomain min="0" name="range" />
      </DoubleVectorProperty>
      <IntVectorProperty command="SetImageHeight" default_values="64" name="ImageHeight" number_of_elements="1">
        <IntRangeDomain max="8192" min="1" name="range" />
      </IntVectorProperty>
      <PropertyGroup label="Point" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="Point" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="VLF" />
      </Hints>
    </SourceProxy>

    <SourceProxy class="vtkLightFieldSlice" label="VLF Slice" name="VLFSlice">
      <Documentation short_help="One subfield of the field as an image of its rays.">
        The rays of the subfield carrying a direction (Direction, or the one nearest DirectionNear),
        at their CrossingIndex-th crossing: radiance, radiance_reverse, depth, element, crossings.
      </Documentation>
      <InputProperty command="SetInputConnection" name="Input">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataObject" />
        </DataTypeDomain>
      </InputProperty>
      <IntVectorProperty command="SetDirection" default_values="-1" name="Direction" number_of_elements="1">
        <IntRangeDomain min="-1" name="range" />
        <Documentation>The direction's index; -1 for the one nearest DirectionNear.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetDirectionNear" default_values="0 0 1" name="DirectionNear" number_of_elements="3">
        <DoubleRangeDomain name="range" />
      </DoubleVectorProperty>
      <IntVectorProperty command="SetCrossingIndex" default_values="0" name="CrossingIndex" number_of_elements="1">
        <Documentation>Which crossing along the direction: 0 the first, -1 the last.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="VLF" />
      </Hints>
    </SourceProxy>

    <SourceProxy class="vtkLightFieldEnergy" label="VLF Energy" name="VLFEnergy">
      <Documentation short_help="The energy ledger of the propagation, per iteration.">
        A table: iteration, emitted, absorbed, escaped, unshot, quadrature, residual.
      </Documentation>
      <InputProperty command="SetInputConnection" name="Input">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataObject" />
        </DataTypeDomain>
      </InputProperty>
      <Hints>
        <ShowInMenu category="VLF" />
        <View type="XYChartView" />
        <Plotable />
      </Hints>
    </SourceProxy>

    <SourceProxy class="vtkLightFieldDynamicObject" label="VLF Dynamic Object" name="VLFDynamicObject">
      <Documentation short_help="A movable object placed in the field.">
        Port 0: the object in world space with irradiance and radiance; port 1: the element mesh
        with its shadow and bounce; port 2: the energy as a one-row table.
      </Documentation>
      <OutputPort index="0" name="Object" />
      <OutputPort index="1" name="Elements" />
      <OutputPort index="2" name="Energy" />
      <InputProperty command="SetInputConnection" name="Input" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataObject" />
        </DataTypeDomain>
        <Documentation>The field.</Documentation>
      </InputProperty>
      <InputProperty command="SetInputConnection" name="Object" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The object: triangles in its own frame.</Documentation>
      </InputProperty>
      <ProxyProperty command="SetTransform" name="Transform">
        <ProxyListDomain name="proxy_list">
          <Proxy group="extended_sources" name="Transform3" />
        </ProxyListDomain>
        <Documentation>The placement: scale (averaged over the axes), rotation, translation.</Documentation>
      </ProxyProperty>
      <IntVectorProperty command="SetShadingMode" default_values="3" name="ShadingMode" number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry text="Simple" value="0" />
          <Entry text="Advanced" value="1" />
          <Entry text="Full" value="2" />
          <Entry text="Field" value="3" />
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty command="SetShadowMode" default_values="4" name="ShadowMode" number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry text="None" value="0" />
          <Entry text="Hard" value="1" />
          <Entry text="Soft" value="2" />
          <Entry text="Full" value="3" />
          <Entry text="Field" value="4" />
        </EnumerationDomain>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetDefaultReflectance" default_values="0.7 0.7 0.7" name="DefaultReflectance"
        number_of_elements="3">
        <DoubleRangeDomain max="1 1 1" min="0 0 0" name="range" />
      </DoubleVectorProperty>
      <IntVectorProperty command="SetSubdivisions" default_values="2" name="Subdivisions" number_of_elements="1">
        <IntRangeDomain max="32" min="1" name="range" />
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="VLF" />
      </Hints>
    </SourceProxy>

    <SourceProxy class="vtkLightFieldToneMap" label="VLF Tone Map" name="VLFToneMap">
      <Documentation short_help="Radiance to 8-bit sRGB colours, as vlf writes PNG files.">
        Adds the unsigned char array srgb (the radiance times 2^Exposure through the sRGB curve)
        as the active scalars; show it with Map Scalars off to see the lit scene.
      </Documentation>
      <InputProperty command="SetInputConnection" name="Input">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" number_of_components="1,3" />
      </InputProperty>
      <StringVectorProperty command="SetInputArrayToProcess" element_types="0 0 0 0 2"
        name="SelectInputScalars" number_of_elements="5" label="Radiance">
        <ArrayListDomain attribute_type="Scalars" name="array_list" input_domain_name="input_array">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </ArrayListDomain>
      </StringVectorProperty>
      <DoubleVectorProperty command="SetExposure" default_values="0" name="Exposure" number_of_elements="1">
        <DoubleRangeDomain name="range" />
        <Documentation>Exposure in stops: the radiance is scaled by 2^Exposure.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="VLF" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
