<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="EvReducer" guid="{6fa7fceb-cc06-bf47-a37f-57bdadd41ef6}" description="Two-stage helical EV reducer z 19/51 and 23/83 ([Nilsson 2013]): speed-driven motor input, torque-driven differential output" generationTool="geartrain 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="EvReducer" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="um" factor="1e6"/>
      <DisplayUnit name="mm" factor="1e3"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="1e-3"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="1e-3"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kJ" factor="1e-3"/>
    </Unit>
    <Unit name="Pa.s">
      <BaseUnit kg="1" m="-1" s="-1"/>
      <DisplayUnit name="mPa.s" factor="1e3"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="lifecycle and step events"/>
    <Category name="logAdvice" description="advice about the physics and the numbers (what real gears would not do, an unusual value, a tolerance taken within its range): logged as warnings, the call returns fmi2OK"/>
    <Category name="logStatusDiscard" description="steps refused before they ran (fmi2Discard), with the reason"/>
    <Category name="logStatusError" description="calls that returned fmi2Error, with the reason"/>
    <Category name="logStatusFatal" description="calls that returned fmi2Fatal"/>
    <Category name="logAll" description="everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.1" tolerance="3e-5" stepSize="1e-4"/>
  <ModelVariables>
    <ScalarVariable name="input.speed" valueReference="0" description="prescribed speed at port input" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5" start="628.3185307179587"/>
    </ScalarVariable>
    <ScalarVariable name="input.torque" valueReference="1" description="torque the port shaft applies to the train at input, positive in the forward sense of its member, the way it turns when the reference speed is positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="input.angle" valueReference="2" description="angle of port node input" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="input.power" valueReference="3" description="mean power the port input put into the train over the last communication step (negative: taken out)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="output.torque" valueReference="4" description="torque applied at port output, positive in the forward sense of its member, the way it turns when the reference speed is positive (a load is negative)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1e10" max="1e10" start="-1530.5"/>
    </ScalarVariable>
    <ScalarVariable name="output.speed" valueReference="5" description="speed of port node output" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="output.angle" valueReference="6" description="angle of port node output" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="output.power" valueReference="7" description="mean power the port output put into the train over the last communication step (negative: taken out)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.dte" valueReference="8" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.force" valueReference="9" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.stiffness" valueReference="10" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.ste" valueReference="11" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.dte_rms" valueReference="12" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.dte_pp" valueReference="13" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.contact" valueReference="14" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.force_max" valueReference="15" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.power_loss" valueReference="16" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.friction_force" valueReference="17" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.friction_coefficient_used" valueReference="18" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.dte" valueReference="19" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.force" valueReference="20" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.stiffness" valueReference="21" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.ste" valueReference="22" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.dte_rms" valueReference="23" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.dte_pp" valueReference="24" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.contact" valueReference="25" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.force_max" valueReference="26" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.power_loss" valueReference="27" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.friction_force" valueReference="28" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.friction_coefficient_used" valueReference="29" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="input_bearing.fx" valueReference="30" description="force bearing input_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="input_bearing.fy" valueReference="31" description="force bearing input_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="input_bearing.fz" valueReference="32" description="force bearing input_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="input_bearing.power_loss" valueReference="33" description="mean power lost in bearing input_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="main_bearing.fx" valueReference="34" description="force bearing main_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="main_bearing.fy" valueReference="35" description="force bearing main_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="main_bearing.fz" valueReference="36" description="force bearing main_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="main_bearing.power_loss" valueReference="37" description="mean power lost in bearing main_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="differential_bearing.fx" valueReference="38" description="force bearing differential_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="differential_bearing.fy" valueReference="39" description="force bearing differential_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="differential_bearing.fz" valueReference="40" description="force bearing differential_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="differential_bearing.power_loss" valueReference="41" description="mean power lost in bearing differential_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.x" valueReference="42" description="translation of the body of gear pinion along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.y" valueReference="43" description="translation of the body of gear pinion along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.z" valueReference="44" description="translation of the body of gear pinion along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.speed" valueReference="45" description="speed of gear pinion" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.x" valueReference="46" description="translation of the body of gear wheel along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.y" valueReference="47" description="translation of the body of gear wheel along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.z" valueReference="48" description="translation of the body of gear wheel along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.speed" valueReference="49" description="speed of gear wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="pinion2.x" valueReference="50" description="translation of the body of gear pinion2 along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="pinion2.y" valueReference="51" description="translation of the body of gear pinion2 along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="pinion2.z" valueReference="52" description="translation of the body of gear pinion2 along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="pinion2.speed" valueReference="53" description="speed of gear pinion2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="ring.x" valueReference="54" description="translation of the body of gear ring along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="ring.y" valueReference="55" description="translation of the body of gear ring along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="ring.z" valueReference="56" description="translation of the body of gear ring along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="ring.speed" valueReference="57" description="speed of gear ring" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="train.power_loss" valueReference="58" description="mean power the whole train lost over the last communication step: teeth friction, bearing losses and every damper" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="train.efficiency" valueReference="59" description="1 - loss / (power the ports put in), means over the last communication step, whichever way the power flows: never above 1; the ports&apos; power out over in over whole mesh cycles of steady running; 0 while no power flows in or the stored energy pays the losses" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="train.heat" valueReference="60" description="heat the train&apos;s losses made since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].frequency" valueReference="61" description="natural frequency 1 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].torsional" valueReference="62" description="fraction of the kinetic energy of mode 1 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].lateral" valueReference="63" description="fraction of the kinetic energy of mode 1 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].axial" valueReference="64" description="fraction of the kinetic energy of mode 1 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].tilt" valueReference="65" description="fraction of the kinetic energy of mode 1 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].mesh_strain" valueReference="66" description="fraction of the strain energy of mode 1 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].bearing_strain" valueReference="67" description="fraction of the strain energy of mode 1 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].part" valueReference="68" description="part with the largest share of the kinetic energy of mode 1: 1 = pinion, 2 = wheel, 3 = pinion2, 4 = ring, 5 = input, 6 = output" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].frequency" valueReference="69" description="natural frequency 2 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].torsional" valueReference="70" description="fraction of the kinetic energy of mode 2 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].lateral" valueReference="71" description="fraction of the kinetic energy of mode 2 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].axial" valueReference="72" description="fraction of the kinetic energy of mode 2 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].tilt" valueReference="73" description="fraction of the kinetic energy of mode 2 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].mesh_strain" valueReference="74" description="fraction of the strain energy of mode 2 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].bearing_strain" valueReference="75" description="fraction of the strain energy of mode 2 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].part" valueReference="76" description="part with the largest share of the kinetic energy of mode 2: 1 = pinion, 2 = wheel, 3 = pinion2, 4 = ring, 5 = input, 6 = output" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].frequency" valueReference="77" description="natural frequency 3 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].torsional" valueReference="78" description="fraction of the kinetic energy of mode 3 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].lateral" valueReference="79" description="fraction of the kinetic energy of mode 3 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].axial" valueReference="80" description="fraction of the kinetic energy of mode 3 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].tilt" valueReference="81" description="fraction of the kinetic energy of mode 3 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].mesh_strain" valueReference="82" description="fraction of the strain energy of mode 3 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].bearing_strain" valueReference="83" description="fraction of the strain energy of mode 3 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].part" valueReference="84" description="part with the largest share of the kinetic energy of mode 3: 1 = pinion, 2 = wheel, 3 = pinion2, 4 = ring, 5 = input, 6 = output" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].frequency" valueReference="85" description="natural frequency 4 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].torsional" valueReference="86" description="fraction of the kinetic energy of mode 4 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].lateral" valueReference="87" description="fraction of the kinetic energy of mode 4 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].axial" valueReference="88" description="fraction of the kinetic energy of mode 4 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].tilt" valueReference="89" description="fraction of the kinetic energy of mode 4 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].mesh_strain" valueReference="90" description="fraction of the strain energy of mode 4 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].bearing_strain" valueReference="91" description="fraction of the strain energy of mode 4 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].part" valueReference="92" description="part with the largest share of the kinetic energy of mode 4: 1 = pinion, 2 = wheel, 3 = pinion2, 4 = ring, 5 = input, 6 = output" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].frequency" valueReference="93" description="natural frequency 5 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].torsional" valueReference="94" description="fraction of the kinetic energy of mode 5 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].lateral" valueReference="95" description="fraction of the kinetic energy of mode 5 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].axial" valueReference="96" description="fraction of the kinetic energy of mode 5 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].tilt" valueReference="97" description="fraction of the kinetic energy of mode 5 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].mesh_strain" valueReference="98" description="fraction of the strain energy of mode 5 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].bearing_strain" valueReference="99" description="fraction of the strain energy of mode 5 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].part" valueReference="100" description="part with the largest share of the kinetic energy of mode 5: 1 = pinion, 2 = wheel, 3 = pinion2, 4 = ring, 5 = input, 6 = output" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].frequency" valueReference="101" description="natural frequency 6 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].torsional" valueReference="102" description="fraction of the kinetic energy of mode 6 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].lateral" valueReference="103" description="fraction of the kinetic energy of mode 6 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].axial" valueReference="104" description="fraction of the kinetic energy of mode 6 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].tilt" valueReference="105" description="fraction of the kinetic energy of mode 6 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].mesh_strain" valueReference="106" description="fraction of the strain energy of mode 6 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].bearing_strain" valueReference="107" description="fraction of the strain energy of mode 6 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].part" valueReference="108" description="part with the largest share of the kinetic energy of mode 6: 1 = pinion, 2 = wheel, 3 = pinion2, 4 = ring, 5 = input, 6 = output" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].frequency" valueReference="109" description="natural frequency 7 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].torsional" valueReference="110" description="fraction of the kinetic energy of mode 7 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].lateral" valueReference="111" description="fraction of the kinetic energy of mode 7 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].axial" valueReference="112" description="fraction of the kinetic energy of mode 7 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].tilt" valueReference="113" description="fraction of the kinetic energy of mode 7 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].mesh_strain" valueReference="114" description="fraction of the strain energy of mode 7 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].bearing_strain" valueReference="115" description="fraction of the strain energy of mode 7 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].part" valueReference="116" description="part with the largest share of the kinetic energy of mode 7: 1 = pinion, 2 = wheel, 3 = pinion2, 4 = ring, 5 = input, 6 = output" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].frequency" valueReference="117" description="natural frequency 8 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].torsional" valueReference="118" description="fraction of the kinetic energy of mode 8 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].lateral" valueReference="119" description="fraction of the kinetic energy of mode 8 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].axial" valueReference="120" description="fraction of the kinetic energy of mode 8 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].tilt" valueReference="121" description="fraction of the kinetic energy of mode 8 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].mesh_strain" valueReference="122" description="fraction of the strain energy of mode 8 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].bearing_strain" valueReference="123" description="fraction of the strain energy of mode 8 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].part" valueReference="124" description="part with the largest share of the kinetic energy of mode 8: 1 = pinion, 2 = wheel, 3 = pinion2, 4 = ring, 5 = input, 6 = output" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].frequency" valueReference="125" description="natural frequency 9 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].torsional" valueReference="126" description="fraction of the kinetic energy of mode 9 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].lateral" valueReference="127" description="fraction of the kinetic energy of mode 9 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].axial" valueReference="128" description="fraction of the kinetic energy of mode 9 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].tilt" valueReference="129" description="fraction of the kinetic energy of mode 9 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].mesh_strain" valueReference="130" description="fraction of the strain energy of mode 9 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].bearing_strain" valueReference="131" description="fraction of the strain energy of mode 9 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].part" valueReference="132" description="part with the largest share of the kinetic energy of mode 9: 1 = pinion, 2 = wheel, 3 = pinion2, 4 = ring, 5 = input, 6 = output" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].frequency" valueReference="133" description="natural frequency 10 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].torsional" valueReference="134" description="fraction of the kinetic energy of mode 10 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].lateral" valueReference="135" description="fraction of the kinetic energy of mode 10 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].axial" valueReference="136" description="fraction of the kinetic energy of mode 10 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].tilt" valueReference="137" description="fraction of the kinetic energy of mode 10 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].mesh_strain" valueReference="138" description="fraction of the strain energy of mode 10 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].bearing_strain" valueReference="139" description="fraction of the strain energy of mode 10 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].part" valueReference="140" description="part with the largest share of the kinetic energy of mode 10: 1 = pinion, 2 = wheel, 3 = pinion2, 4 = ring, 5 = input, 6 = output" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].frequency" valueReference="141" description="natural frequency 11 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].torsional" valueReference="142" description="fraction of the kinetic energy of mode 11 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].lateral" valueReference="143" description="fraction of the kinetic energy of mode 11 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].axial" valueReference="144" description="fraction of the kinetic energy of mode 11 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].tilt" valueReference="145" description="fraction of the kinetic energy of mode 11 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].mesh_strain" valueReference="146" description="fraction of the strain energy of mode 11 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].bearing_strain" valueReference="147" description="fraction of the strain energy of mode 11 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].part" valueReference="148" description="part with the largest share of the kinetic energy of mode 11: 1 = pinion, 2 = wheel, 3 = pinion2, 4 = ring, 5 = input, 6 = output" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].frequency" valueReference="149" description="natural frequency 12 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].torsional" valueReference="150" description="fraction of the kinetic energy of mode 12 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].lateral" valueReference="151" description="fraction of the kinetic energy of mode 12 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].axial" valueReference="152" description="fraction of the kinetic energy of mode 12 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].tilt" valueReference="153" description="fraction of the kinetic energy of mode 12 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].mesh_strain" valueReference="154" description="fraction of the strain energy of mode 12 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].bearing_strain" valueReference="155" description="fraction of the strain energy of mode 12 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].part" valueReference="156" description="part with the largest share of the kinetic energy of mode 12: 1 = pinion, 2 = wheel, 3 = pinion2, 4 = ring, 5 = input, 6 = output" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].frequency" valueReference="157" description="natural frequency 13 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].torsional" valueReference="158" description="fraction of the kinetic energy of mode 13 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].lateral" valueReference="159" description="fraction of the kinetic energy of mode 13 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].axial" valueReference="160" description="fraction of the kinetic energy of mode 13 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].tilt" valueReference="161" description="fraction of the kinetic energy of mode 13 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].mesh_strain" valueReference="162" description="fraction of the strain energy of mode 13 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].bearing_strain" valueReference="163" description="fraction of the strain energy of mode 13 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].part" valueReference="164" description="part with the largest share of the kinetic energy of mode 13: 1 = pinion, 2 = wheel, 3 = pinion2, 4 = ring, 5 = input, 6 = output" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].frequency" valueReference="165" description="natural frequency 14 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].torsional" valueReference="166" description="fraction of the kinetic energy of mode 14 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].lateral" valueReference="167" description="fraction of the kinetic energy of mode 14 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].axial" valueReference="168" description="fraction of the kinetic energy of mode 14 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].tilt" valueReference="169" description="fraction of the kinetic energy of mode 14 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].mesh_strain" valueReference="170" description="fraction of the strain energy of mode 14 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].bearing_strain" valueReference="171" description="fraction of the strain energy of mode 14 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].part" valueReference="172" description="part with the largest share of the kinetic energy of mode 14: 1 = pinion, 2 = wheel, 3 = pinion2, 4 = ring, 5 = input, 6 = output" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.base_radius" valueReference="173" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.base_radius" valueReference="174" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="pinion2.base_radius" valueReference="175" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="ring.base_radius" valueReference="176" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.base_helix_angle" valueReference="177" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.contact_ratio" valueReference="178" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.transverse_contact_ratio" valueReference="179" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.overlap_ratio" valueReference="180" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.working_pressure_angle" valueReference="181" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.base_helix_angle" valueReference="182" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.contact_ratio" valueReference="183" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.transverse_contact_ratio" valueReference="184" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.overlap_ratio" valueReference="185" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.working_pressure_angle" valueReference="186" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.teeth" valueReference="187" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="19"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.normal_module" valueReference="188" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0025"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.normal_pressure_angle" valueReference="189" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.helix_angle" valueReference="190" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.5610657586508612"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.face_width" valueReference="191" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0312"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.profile_shift" valueReference="192" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.addendum_coefficient" valueReference="193" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.dedendum_coefficient" valueReference="194" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.mass" valueReference="195" description="mass of the gear&apos;s body (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="0.96"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.inertia" valueReference="196" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.teeth" valueReference="197" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="51"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.normal_module" valueReference="198" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0025"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.normal_pressure_angle" valueReference="199" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.helix_angle" valueReference="200" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.5610657586508612"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.face_width" valueReference="201" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0312"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.profile_shift" valueReference="202" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.addendum_coefficient" valueReference="203" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.dedendum_coefficient" valueReference="204" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.mass" valueReference="205" description="mass of the gear&apos;s body (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.inertia" valueReference="206" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="pinion2.teeth" valueReference="207" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="23"/>
    </ScalarVariable>
    <ScalarVariable name="pinion2.normal_module" valueReference="208" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0025"/>
    </ScalarVariable>
    <ScalarVariable name="pinion2.normal_pressure_angle" valueReference="209" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="pinion2.helix_angle" valueReference="210" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.5610657586508612"/>
    </ScalarVariable>
    <ScalarVariable name="pinion2.face_width" valueReference="211" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.05839"/>
    </ScalarVariable>
    <ScalarVariable name="pinion2.profile_shift" valueReference="212" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion2.addendum_coefficient" valueReference="213" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="pinion2.dedendum_coefficient" valueReference="214" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="pinion2.mass" valueReference="215" description="mass of the gear&apos;s body (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="1.17"/>
    </ScalarVariable>
    <ScalarVariable name="pinion2.inertia" valueReference="216" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="ring.teeth" valueReference="217" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="83"/>
    </ScalarVariable>
    <ScalarVariable name="ring.normal_module" valueReference="218" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0025"/>
    </ScalarVariable>
    <ScalarVariable name="ring.normal_pressure_angle" valueReference="219" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="ring.helix_angle" valueReference="220" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.5610657586508612"/>
    </ScalarVariable>
    <ScalarVariable name="ring.face_width" valueReference="221" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.05839"/>
    </ScalarVariable>
    <ScalarVariable name="ring.profile_shift" valueReference="222" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ring.addendum_coefficient" valueReference="223" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="ring.dedendum_coefficient" valueReference="224" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="ring.mass" valueReference="225" description="mass of the gear&apos;s body (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="4.39"/>
    </ScalarVariable>
    <ScalarVariable name="ring.inertia" valueReference="226" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="input_bearing.kx" valueReference="227" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="input_bearing.ky" valueReference="228" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="input_bearing.kz" valueReference="229" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="1e8"/>
    </ScalarVariable>
    <ScalarVariable name="input_bearing.damping_ratio" valueReference="230" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="input_bearing.drag_torque" valueReference="231" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input_bearing.friction_coefficient" valueReference="232" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input_bearing.mean_diameter" valueReference="233" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="main_bearing.kx" valueReference="234" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="3e8"/>
    </ScalarVariable>
    <ScalarVariable name="main_bearing.ky" valueReference="235" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="3e8"/>
    </ScalarVariable>
    <ScalarVariable name="main_bearing.kz" valueReference="236" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="1.5e8"/>
    </ScalarVariable>
    <ScalarVariable name="main_bearing.damping_ratio" valueReference="237" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="main_bearing.drag_torque" valueReference="238" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="main_bearing.friction_coefficient" valueReference="239" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="main_bearing.mean_diameter" valueReference="240" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="differential_bearing.kx" valueReference="241" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="4e8"/>
    </ScalarVariable>
    <ScalarVariable name="differential_bearing.ky" valueReference="242" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="4e8"/>
    </ScalarVariable>
    <ScalarVariable name="differential_bearing.kz" valueReference="243" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="differential_bearing.damping_ratio" valueReference="244" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="differential_bearing.drag_torque" valueReference="245" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="differential_bearing.friction_coefficient" valueReference="246" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="differential_bearing.mean_diameter" valueReference="247" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="main_shaft_torsion.k" valueReference="248" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="2e5"/>
    </ScalarVariable>
    <ScalarVariable name="main_shaft_torsion.damping_ratio" valueReference="249" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.installation_angle" valueReference="250" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.center_distance" valueReference="251" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.k_mean" valueReference="252" description="mean normal-plane mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="4.19e8"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.k_scale" valueReference="253" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.ripple_scale" valueReference="254" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.te_scale" valueReference="255" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.te_amplitude" valueReference="256" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.te_phase" valueReference="257" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.stiffness_cos[1]" valueReference="258" description="cosine amplitude of stiffness harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="1.15e7"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.ste_mean" valueReference="259" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.ste_cos[1]" valueReference="260" description="cosine amplitude of static TE harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-2e-7"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.damping_ratio" valueReference="261" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.backlash" valueReference="262" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.friction_coefficient" valueReference="263" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.oil_viscosity" valueReference="264" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.roughness" valueReference="265" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.lubricant_factor" valueReference="266" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="first_contact.phase" valueReference="267" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.installation_angle" valueReference="268" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.center_distance" valueReference="269" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.k_mean" valueReference="270" description="mean normal-plane mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="7.6e8"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.k_scale" valueReference="271" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.ripple_scale" valueReference="272" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.te_scale" valueReference="273" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.te_amplitude" valueReference="274" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.te_phase" valueReference="275" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.stiffness_cos[1]" valueReference="276" description="cosine amplitude of stiffness harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="1.5e7"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.ste_mean" valueReference="277" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.ste_cos[1]" valueReference="278" description="cosine amplitude of static TE harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-1.5e-7"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.damping_ratio" valueReference="279" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.backlash" valueReference="280" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.friction_coefficient" valueReference="281" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.oil_viscosity" valueReference="282" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.roughness" valueReference="283" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.lubricant_factor" valueReference="284" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="second_contact.phase" valueReference="285" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input.shaft_k" valueReference="286" description="torsional stiffness of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="2e4"/>
    </ScalarVariable>
    <ScalarVariable name="input.shaft_damping_ratio" valueReference="287" description="damping ratio of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="output.inertia" valueReference="288" description="inertia of the port node" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="output.shaft_k" valueReference="289" description="torsional stiffness of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="2e5"/>
    </ScalarVariable>
    <ScalarVariable name="output.shaft_damping_ratio" valueReference="290" description="damping ratio of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="solver.tolerance" valueReference="291" description="relative tolerance of the error-controlled integrator" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-14" max="0.01" start="3e-5"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method" valueReference="292" description="integration method: 1 Dormand-Prince 5(4) (explicit, the default), 2 TR-BDF2 (implicit, L-stable: for very stiff bearings), 3 ARK4(3)6L implicit-explicit (the mean-stiffness system implicit: for trains whose stiff modes set the step)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="input.reaction_torque" valueReference="293" description="torque the train applies through port input to what drives it, -input.torque: the torque input of a torque-driven port of another FMU connected to this one (the OSP port group of input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="output.shaft_torque" valueReference="294" description="torque the shaft of torque-driven port output applies to the train, in the sense of output.torque: the input torque less what the port node&apos;s inertia takes (a motor&apos;s shaft torque)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="3" dependencies="" dependenciesKind=""/>
      <Unknown index="4" dependencies="" dependenciesKind=""/>
      <Unknown index="6" dependencies="" dependenciesKind=""/>
      <Unknown index="7" dependencies="" dependenciesKind=""/>
      <Unknown index="8" dependencies="" dependenciesKind=""/>
      <Unknown index="9" dependencies="" dependenciesKind=""/>
      <Unknown index="10" dependencies="" dependenciesKind=""/>
      <Unknown index="11" dependencies="" dependenciesKind=""/>
      <Unknown index="12" dependencies="" dependenciesKind=""/>
      <Unknown index="13" dependencies="" dependenciesKind=""/>
      <Unknown index="14" dependencies="" dependenciesKind=""/>
      <Unknown index="15" dependencies="" dependenciesKind=""/>
      <Unknown index="16" dependencies="" dependenciesKind=""/>
      <Unknown index="17" dependencies="" dependenciesKind=""/>
      <Unknown index="18" dependencies="" dependenciesKind=""/>
      <Unknown index="19" dependencies="" dependenciesKind=""/>
      <Unknown index="20" dependencies="" dependenciesKind=""/>
      <Unknown index="21" dependencies="" dependenciesKind=""/>
      <Unknown index="22" dependencies="" dependenciesKind=""/>
      <Unknown index="23" dependencies="" dependenciesKind=""/>
      <Unknown index="24" dependencies="" dependenciesKind=""/>
      <Unknown index="25" dependencies="" dependenciesKind=""/>
      <Unknown index="26" dependencies="" dependenciesKind=""/>
      <Unknown index="27" dependencies="" dependenciesKind=""/>
      <Unknown index="28" dependencies="" dependenciesKind=""/>
      <Unknown index="29" dependencies="" dependenciesKind=""/>
      <Unknown index="30" dependencies="" dependenciesKind=""/>
      <Unknown index="31" dependencies="" dependenciesKind=""/>
      <Unknown index="32" dependencies="" dependenciesKind=""/>
      <Unknown index="33" dependencies="" dependenciesKind=""/>
      <Unknown index="34" dependencies="" dependenciesKind=""/>
      <Unknown index="35" dependencies="" dependenciesKind=""/>
      <Unknown index="36" dependencies="" dependenciesKind=""/>
      <Unknown index="37" dependencies="" dependenciesKind=""/>
      <Unknown index="38" dependencies="" dependenciesKind=""/>
      <Unknown index="39" dependencies="" dependenciesKind=""/>
      <Unknown index="40" dependencies="" dependenciesKind=""/>
      <Unknown index="41" dependencies="" dependenciesKind=""/>
      <Unknown index="42" dependencies="" dependenciesKind=""/>
      <Unknown index="43" dependencies="" dependenciesKind=""/>
      <Unknown index="44" dependencies="" dependenciesKind=""/>
      <Unknown index="45" dependencies="" dependenciesKind=""/>
      <Unknown index="46" dependencies="" dependenciesKind=""/>
      <Unknown index="47" dependencies="" dependenciesKind=""/>
      <Unknown index="48" dependencies="" dependenciesKind=""/>
      <Unknown index="49" dependencies="" dependenciesKind=""/>
      <Unknown index="50" dependencies="" dependenciesKind=""/>
      <Unknown index="51" dependencies="" dependenciesKind=""/>
      <Unknown index="52" dependencies="" dependenciesKind=""/>
      <Unknown index="53" dependencies="" dependenciesKind=""/>
      <Unknown index="54" dependencies="" dependenciesKind=""/>
      <Unknown index="55" dependencies="" dependenciesKind=""/>
      <Unknown index="56" dependencies="" dependenciesKind=""/>
      <Unknown index="57" dependencies="" dependenciesKind=""/>
      <Unknown index="58" dependencies="" dependenciesKind=""/>
      <Unknown index="59" dependencies="" dependenciesKind=""/>
      <Unknown index="60" dependencies="" dependenciesKind=""/>
      <Unknown index="61" dependencies="" dependenciesKind=""/>
      <Unknown index="294" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="295" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="3" dependencies="" dependenciesKind=""/>
      <Unknown index="4" dependencies="" dependenciesKind=""/>
      <Unknown index="6" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="7" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="8" dependencies="" dependenciesKind=""/>
      <Unknown index="9" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="10" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="11" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="12" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="13" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="14" dependencies="" dependenciesKind=""/>
      <Unknown index="15" dependencies="" dependenciesKind=""/>
      <Unknown index="16" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="17" dependencies="" dependenciesKind=""/>
      <Unknown index="18" dependencies="" dependenciesKind=""/>
      <Unknown index="19" dependencies="" dependenciesKind=""/>
      <Unknown index="20" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="21" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="22" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="23" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="24" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="25" dependencies="" dependenciesKind=""/>
      <Unknown index="26" dependencies="" dependenciesKind=""/>
      <Unknown index="27" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="28" dependencies="" dependenciesKind=""/>
      <Unknown index="29" dependencies="" dependenciesKind=""/>
      <Unknown index="30" dependencies="" dependenciesKind=""/>
      <Unknown index="31" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="32" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="33" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="34" dependencies="" dependenciesKind=""/>
      <Unknown index="35" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="36" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="37" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="38" dependencies="" dependenciesKind=""/>
      <Unknown index="39" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="40" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="41" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="42" dependencies="" dependenciesKind=""/>
      <Unknown index="43" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="44" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="45" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="46" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="47" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="48" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="49" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="50" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="51" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="52" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="53" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="54" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="55" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="56" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="57" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="58" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="59" dependencies="" dependenciesKind=""/>
      <Unknown index="60" dependencies="" dependenciesKind=""/>
      <Unknown index="61" dependencies="" dependenciesKind=""/>
      <Unknown index="62" dependencies="" dependenciesKind=""/>
      <Unknown index="63" dependencies="" dependenciesKind=""/>
      <Unknown index="64" dependencies="" dependenciesKind=""/>
      <Unknown index="65" dependencies="" dependenciesKind=""/>
      <Unknown index="66" dependencies="" dependenciesKind=""/>
      <Unknown index="67" dependencies="" dependenciesKind=""/>
      <Unknown index="68" dependencies="" dependenciesKind=""/>
      <Unknown index="69" dependencies="" dependenciesKind=""/>
      <Unknown index="70" dependencies="" dependenciesKind=""/>
      <Unknown index="71" dependencies="" dependenciesKind=""/>
      <Unknown index="72" dependencies="" dependenciesKind=""/>
      <Unknown index="73" dependencies="" dependenciesKind=""/>
      <Unknown index="74" dependencies="" dependenciesKind=""/>
      <Unknown index="75" dependencies="" dependenciesKind=""/>
      <Unknown index="76" dependencies="" dependenciesKind=""/>
      <Unknown index="77" dependencies="" dependenciesKind=""/>
      <Unknown index="78" dependencies="" dependenciesKind=""/>
      <Unknown index="79" dependencies="" dependenciesKind=""/>
      <Unknown index="80" dependencies="" dependenciesKind=""/>
      <Unknown index="81" dependencies="" dependenciesKind=""/>
      <Unknown index="82" dependencies="" dependenciesKind=""/>
      <Unknown index="83" dependencies="" dependenciesKind=""/>
      <Unknown index="84" dependencies="" dependenciesKind=""/>
      <Unknown index="85" dependencies="" dependenciesKind=""/>
      <Unknown index="86" dependencies="" dependenciesKind=""/>
      <Unknown index="87" dependencies="" dependenciesKind=""/>
      <Unknown index="88" dependencies="" dependenciesKind=""/>
      <Unknown index="89" dependencies="" dependenciesKind=""/>
      <Unknown index="90" dependencies="" dependenciesKind=""/>
      <Unknown index="91" dependencies="" dependenciesKind=""/>
      <Unknown index="92" dependencies="" dependenciesKind=""/>
      <Unknown index="93" dependencies="" dependenciesKind=""/>
      <Unknown index="94" dependencies="" dependenciesKind=""/>
      <Unknown index="95" dependencies="" dependenciesKind=""/>
      <Unknown index="96" dependencies="" dependenciesKind=""/>
      <Unknown index="97" dependencies="" dependenciesKind=""/>
      <Unknown index="98" dependencies="" dependenciesKind=""/>
      <Unknown index="99" dependencies="" dependenciesKind=""/>
      <Unknown index="100" dependencies="" dependenciesKind=""/>
      <Unknown index="101" dependencies="" dependenciesKind=""/>
      <Unknown index="102" dependencies="" dependenciesKind=""/>
      <Unknown index="103" dependencies="" dependenciesKind=""/>
      <Unknown index="104" dependencies="" dependenciesKind=""/>
      <Unknown index="105" dependencies="" dependenciesKind=""/>
      <Unknown index="106" dependencies="" dependenciesKind=""/>
      <Unknown index="107" dependencies="" dependenciesKind=""/>
      <Unknown index="108" dependencies="" dependenciesKind=""/>
      <Unknown index="109" dependencies="" dependenciesKind=""/>
      <Unknown index="110" dependencies="" dependenciesKind=""/>
      <Unknown index="111" dependencies="" dependenciesKind=""/>
      <Unknown index="112" dependencies="" dependenciesKind=""/>
      <Unknown index="113" dependencies="" dependenciesKind=""/>
      <Unknown index="114" dependencies="" dependenciesKind=""/>
      <Unknown index="115" dependencies="" dependenciesKind=""/>
      <Unknown index="116" dependencies="" dependenciesKind=""/>
      <Unknown index="117" dependencies="" dependenciesKind=""/>
      <Unknown index="118" dependencies="" dependenciesKind=""/>
      <Unknown index="119" dependencies="" dependenciesKind=""/>
      <Unknown index="120" dependencies="" dependenciesKind=""/>
      <Unknown index="121" dependencies="" dependenciesKind=""/>
      <Unknown index="122" dependencies="" dependenciesKind=""/>
      <Unknown index="123" dependencies="" dependenciesKind=""/>
      <Unknown index="124" dependencies="" dependenciesKind=""/>
      <Unknown index="125" dependencies="" dependenciesKind=""/>
      <Unknown index="126" dependencies="" dependenciesKind=""/>
      <Unknown index="127" dependencies="" dependenciesKind=""/>
      <Unknown index="128" dependencies="" dependenciesKind=""/>
      <Unknown index="129" dependencies="" dependenciesKind=""/>
      <Unknown index="130" dependencies="" dependenciesKind=""/>
      <Unknown index="131" dependencies="" dependenciesKind=""/>
      <Unknown index="132" dependencies="" dependenciesKind=""/>
      <Unknown index="133" dependencies="" dependenciesKind=""/>
      <Unknown index="134" dependencies="" dependenciesKind=""/>
      <Unknown index="135" dependencies="" dependenciesKind=""/>
      <Unknown index="136" dependencies="" dependenciesKind=""/>
      <Unknown index="137" dependencies="" dependenciesKind=""/>
      <Unknown index="138" dependencies="" dependenciesKind=""/>
      <Unknown index="139" dependencies="" dependenciesKind=""/>
      <Unknown index="140" dependencies="" dependenciesKind=""/>
      <Unknown index="141" dependencies="" dependenciesKind=""/>
      <Unknown index="142" dependencies="" dependenciesKind=""/>
      <Unknown index="143" dependencies="" dependenciesKind=""/>
      <Unknown index="144" dependencies="" dependenciesKind=""/>
      <Unknown index="145" dependencies="" dependenciesKind=""/>
      <Unknown index="146" dependencies="" dependenciesKind=""/>
      <Unknown index="147" dependencies="" dependenciesKind=""/>
      <Unknown index="148" dependencies="" dependenciesKind=""/>
      <Unknown index="149" dependencies="" dependenciesKind=""/>
      <Unknown index="150" dependencies="" dependenciesKind=""/>
      <Unknown index="151" dependencies="" dependenciesKind=""/>
      <Unknown index="152" dependencies="" dependenciesKind=""/>
      <Unknown index="153" dependencies="" dependenciesKind=""/>
      <Unknown index="154" dependencies="" dependenciesKind=""/>
      <Unknown index="155" dependencies="" dependenciesKind=""/>
      <Unknown index="156" dependencies="" dependenciesKind=""/>
      <Unknown index="157" dependencies="" dependenciesKind=""/>
      <Unknown index="158" dependencies="" dependenciesKind=""/>
      <Unknown index="159" dependencies="" dependenciesKind=""/>
      <Unknown index="160" dependencies="" dependenciesKind=""/>
      <Unknown index="161" dependencies="" dependenciesKind=""/>
      <Unknown index="162" dependencies="" dependenciesKind=""/>
      <Unknown index="163" dependencies="" dependenciesKind=""/>
      <Unknown index="164" dependencies="" dependenciesKind=""/>
      <Unknown index="165" dependencies="" dependenciesKind=""/>
      <Unknown index="166" dependencies="" dependenciesKind=""/>
      <Unknown index="167" dependencies="" dependenciesKind=""/>
      <Unknown index="168" dependencies="" dependenciesKind=""/>
      <Unknown index="169" dependencies="" dependenciesKind=""/>
      <Unknown index="170" dependencies="" dependenciesKind=""/>
      <Unknown index="171" dependencies="" dependenciesKind=""/>
      <Unknown index="172" dependencies="" dependenciesKind=""/>
      <Unknown index="173" dependencies="" dependenciesKind=""/>
      <Unknown index="174" dependencies="" dependenciesKind=""/>
      <Unknown index="175" dependencies="" dependenciesKind=""/>
      <Unknown index="176" dependencies="" dependenciesKind=""/>
      <Unknown index="177" dependencies="" dependenciesKind=""/>
      <Unknown index="178" dependencies="" dependenciesKind=""/>
      <Unknown index="179" dependencies="" dependenciesKind=""/>
      <Unknown index="180" dependencies="" dependenciesKind=""/>
      <Unknown index="181" dependencies="" dependenciesKind=""/>
      <Unknown index="182" dependencies="" dependenciesKind=""/>
      <Unknown index="183" dependencies="" dependenciesKind=""/>
      <Unknown index="184" dependencies="" dependenciesKind=""/>
      <Unknown index="185" dependencies="" dependenciesKind=""/>
      <Unknown index="186" dependencies="" dependenciesKind=""/>
      <Unknown index="187" dependencies="" dependenciesKind=""/>
      <Unknown index="197" dependencies="" dependenciesKind=""/>
      <Unknown index="207" dependencies="" dependenciesKind=""/>
      <Unknown index="217" dependencies="" dependenciesKind=""/>
      <Unknown index="227" dependencies="" dependenciesKind=""/>
      <Unknown index="252" dependencies="" dependenciesKind=""/>
      <Unknown index="270" dependencies="" dependenciesKind=""/>
      <Unknown index="294" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="295" dependencies="5" dependenciesKind="dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
