<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FaceGearSplit" guid="{20635bb4-9066-1586-6363-80be4a836feb}" description="Face-gear / spur double split drive ([Jin et al. 2018]): input pinion, two face gears, four compound gears, output gear; stages input_stage, &lt;side&gt;_split, &lt;side&gt;_confluence" generationTool="geartrain 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="FaceGearSplit" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  <DefaultExperiment startTime="0" stopTime="0.05" tolerance="1e-4" stepSize="1e-4"/>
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
    <ScalarVariable name="output_shaft.torque" valueReference="4" description="torque applied at port output_shaft, positive in the forward sense of its member, the way it turns when the reference speed is positive (a load is negative)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1e10" max="1e10" start="-28294"/>
    </ScalarVariable>
    <ScalarVariable name="output_shaft.speed" valueReference="5" description="speed of port node output_shaft" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="output_shaft.angle" valueReference="6" description="angle of port node output_shaft" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="output_shaft.power" valueReference="7" description="mean power the port output_shaft put into the train over the last communication step (negative: taken out)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.dte" valueReference="8" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.force" valueReference="9" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.stiffness" valueReference="10" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.ste" valueReference="11" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.dte_rms" valueReference="12" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.dte_pp" valueReference="13" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.contact" valueReference="14" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.force_max" valueReference="15" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.power_loss" valueReference="16" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.friction_force" valueReference="17" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.friction_coefficient_used" valueReference="18" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.dte" valueReference="19" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.force" valueReference="20" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.stiffness" valueReference="21" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.ste" valueReference="22" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.dte_rms" valueReference="23" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.dte_pp" valueReference="24" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.contact" valueReference="25" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.force_max" valueReference="26" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.power_loss" valueReference="27" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.friction_force" valueReference="28" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.friction_coefficient_used" valueReference="29" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.dte" valueReference="30" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.force" valueReference="31" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.stiffness" valueReference="32" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.ste" valueReference="33" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.dte_rms" valueReference="34" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.dte_pp" valueReference="35" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.contact" valueReference="36" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.force_max" valueReference="37" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.power_loss" valueReference="38" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.friction_force" valueReference="39" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.friction_coefficient_used" valueReference="40" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.dte" valueReference="41" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.force" valueReference="42" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.stiffness" valueReference="43" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.ste" valueReference="44" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.dte_rms" valueReference="45" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.dte_pp" valueReference="46" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.contact" valueReference="47" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.force_max" valueReference="48" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.power_loss" valueReference="49" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.friction_force" valueReference="50" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.friction_coefficient_used" valueReference="51" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.dte" valueReference="52" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.force" valueReference="53" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.stiffness" valueReference="54" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.ste" valueReference="55" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.dte_rms" valueReference="56" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.dte_pp" valueReference="57" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.contact" valueReference="58" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.force_max" valueReference="59" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.power_loss" valueReference="60" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.friction_force" valueReference="61" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.friction_coefficient_used" valueReference="62" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.dte" valueReference="63" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.force" valueReference="64" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.stiffness" valueReference="65" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.ste" valueReference="66" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.dte_rms" valueReference="67" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.dte_pp" valueReference="68" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.contact" valueReference="69" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.force_max" valueReference="70" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.power_loss" valueReference="71" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.friction_force" valueReference="72" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.friction_coefficient_used" valueReference="73" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.dte" valueReference="74" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.force" valueReference="75" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.stiffness" valueReference="76" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.ste" valueReference="77" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.dte_rms" valueReference="78" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.dte_pp" valueReference="79" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.contact" valueReference="80" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.force_max" valueReference="81" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.power_loss" valueReference="82" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.friction_force" valueReference="83" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.friction_coefficient_used" valueReference="84" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.dte" valueReference="85" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.force" valueReference="86" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.stiffness" valueReference="87" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.ste" valueReference="88" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.dte_rms" valueReference="89" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.dte_pp" valueReference="90" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.contact" valueReference="91" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.force_max" valueReference="92" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.power_loss" valueReference="93" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.friction_force" valueReference="94" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.friction_coefficient_used" valueReference="95" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.dte" valueReference="96" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.force" valueReference="97" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.stiffness" valueReference="98" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.ste" valueReference="99" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.dte_rms" valueReference="100" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.dte_pp" valueReference="101" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.contact" valueReference="102" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.force_max" valueReference="103" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.power_loss" valueReference="104" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.friction_force" valueReference="105" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.friction_coefficient_used" valueReference="106" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.dte" valueReference="107" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.force" valueReference="108" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.stiffness" valueReference="109" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.ste" valueReference="110" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.dte_rms" valueReference="111" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.dte_pp" valueReference="112" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.contact" valueReference="113" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.force_max" valueReference="114" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.power_loss" valueReference="115" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.friction_force" valueReference="116" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.friction_coefficient_used" valueReference="117" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="input_bearing.fx" valueReference="118" description="force bearing input_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="input_bearing.fy" valueReference="119" description="force bearing input_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="input_bearing.fz" valueReference="120" description="force bearing input_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="input_bearing.power_loss" valueReference="121" description="mean power lost in bearing input_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_bearing.fx" valueReference="122" description="force bearing right_split_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_bearing.fy" valueReference="123" description="force bearing right_split_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_bearing.fz" valueReference="124" description="force bearing right_split_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_bearing.power_loss" valueReference="125" description="mean power lost in bearing right_split_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_bearing.fx" valueReference="126" description="force bearing left_split_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_bearing.fy" valueReference="127" description="force bearing left_split_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_bearing.fz" valueReference="128" description="force bearing left_split_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_bearing.power_loss" valueReference="129" description="mean power lost in bearing left_split_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_bearing.fx" valueReference="130" description="force bearing right_1_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_bearing.fy" valueReference="131" description="force bearing right_1_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_bearing.fz" valueReference="132" description="force bearing right_1_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_bearing.power_loss" valueReference="133" description="mean power lost in bearing right_1_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_bearing.fx" valueReference="134" description="force bearing right_2_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_bearing.fy" valueReference="135" description="force bearing right_2_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_bearing.fz" valueReference="136" description="force bearing right_2_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_bearing.power_loss" valueReference="137" description="mean power lost in bearing right_2_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_bearing.fx" valueReference="138" description="force bearing left_1_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_bearing.fy" valueReference="139" description="force bearing left_1_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_bearing.fz" valueReference="140" description="force bearing left_1_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_bearing.power_loss" valueReference="141" description="mean power lost in bearing left_1_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_bearing.fx" valueReference="142" description="force bearing left_2_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_bearing.fy" valueReference="143" description="force bearing left_2_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_bearing.fz" valueReference="144" description="force bearing left_2_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_bearing.power_loss" valueReference="145" description="mean power lost in bearing left_2_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="output_bearing.fx" valueReference="146" description="force bearing output_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="output_bearing.fy" valueReference="147" description="force bearing output_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="output_bearing.fz" valueReference="148" description="force bearing output_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="output_bearing.power_loss" valueReference="149" description="mean power lost in bearing output_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="input_pinion.x" valueReference="150" description="translation of the body of gear input_pinion along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="input_pinion.y" valueReference="151" description="translation of the body of gear input_pinion along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="input_pinion.z" valueReference="152" description="translation of the body of gear input_pinion along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="input_pinion.speed" valueReference="153" description="speed of gear input_pinion" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="right_face.x" valueReference="154" description="translation of the body of gear right_face along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_face.y" valueReference="155" description="translation of the body of gear right_face along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_face.z" valueReference="156" description="translation of the body of gear right_face along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_face.speed" valueReference="157" description="speed of gear right_face" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="left_face.x" valueReference="158" description="translation of the body of gear left_face along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_face.y" valueReference="159" description="translation of the body of gear left_face along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_face.z" valueReference="160" description="translation of the body of gear left_face along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_face.speed" valueReference="161" description="speed of gear left_face" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_pinion.x" valueReference="162" description="translation of the body of gear right_split_pinion along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_pinion.y" valueReference="163" description="translation of the body of gear right_split_pinion along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_pinion.z" valueReference="164" description="translation of the body of gear right_split_pinion along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_pinion.speed" valueReference="165" description="speed of gear right_split_pinion" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_pinion.x" valueReference="166" description="translation of the body of gear left_split_pinion along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_pinion.y" valueReference="167" description="translation of the body of gear left_split_pinion along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_pinion.z" valueReference="168" description="translation of the body of gear left_split_pinion along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_pinion.speed" valueReference="169" description="speed of gear left_split_pinion" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.x" valueReference="170" description="translation of the body of gear right_1_spur along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.y" valueReference="171" description="translation of the body of gear right_1_spur along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.z" valueReference="172" description="translation of the body of gear right_1_spur along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.speed" valueReference="173" description="speed of gear right_1_spur" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.x" valueReference="174" description="translation of the body of gear right_2_spur along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.y" valueReference="175" description="translation of the body of gear right_2_spur along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.z" valueReference="176" description="translation of the body of gear right_2_spur along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.speed" valueReference="177" description="speed of gear right_2_spur" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.x" valueReference="178" description="translation of the body of gear left_1_spur along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.y" valueReference="179" description="translation of the body of gear left_1_spur along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.z" valueReference="180" description="translation of the body of gear left_1_spur along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.speed" valueReference="181" description="speed of gear left_1_spur" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.x" valueReference="182" description="translation of the body of gear left_2_spur along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.y" valueReference="183" description="translation of the body of gear left_2_spur along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.z" valueReference="184" description="translation of the body of gear left_2_spur along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.speed" valueReference="185" description="speed of gear left_2_spur" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_pinion.x" valueReference="186" description="translation of the body of gear right_1_pinion along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_pinion.y" valueReference="187" description="translation of the body of gear right_1_pinion along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_pinion.z" valueReference="188" description="translation of the body of gear right_1_pinion along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_pinion.speed" valueReference="189" description="speed of gear right_1_pinion" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_pinion.x" valueReference="190" description="translation of the body of gear right_2_pinion along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_pinion.y" valueReference="191" description="translation of the body of gear right_2_pinion along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_pinion.z" valueReference="192" description="translation of the body of gear right_2_pinion along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_pinion.speed" valueReference="193" description="speed of gear right_2_pinion" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_pinion.x" valueReference="194" description="translation of the body of gear left_1_pinion along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_pinion.y" valueReference="195" description="translation of the body of gear left_1_pinion along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_pinion.z" valueReference="196" description="translation of the body of gear left_1_pinion along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_pinion.speed" valueReference="197" description="speed of gear left_1_pinion" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_pinion.x" valueReference="198" description="translation of the body of gear left_2_pinion along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_pinion.y" valueReference="199" description="translation of the body of gear left_2_pinion along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_pinion.z" valueReference="200" description="translation of the body of gear left_2_pinion along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_pinion.speed" valueReference="201" description="speed of gear left_2_pinion" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="output.x" valueReference="202" description="translation of the body of gear output along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="output.y" valueReference="203" description="translation of the body of gear output along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="output.z" valueReference="204" description="translation of the body of gear output along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="output.speed" valueReference="205" description="speed of gear output" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="input_stage.load_sharing" valueReference="206" description="load sharing coefficient Omega: the largest N max(P_k) / sum max(P_k) over the tooth periods so far ([Double-input split n.d.] eq. 10-12)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="input_stage.load_sharing_period" valueReference="207" description="N max(P_k) / sum max(P_k) over the last complete tooth period ([Double-input split n.d.] eq. 10)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split.load_sharing" valueReference="208" description="load sharing coefficient Omega: the largest N max(P_k) / sum max(P_k) over the tooth periods so far ([Double-input split n.d.] eq. 10-12)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split.load_sharing_period" valueReference="209" description="N max(P_k) / sum max(P_k) over the last complete tooth period ([Double-input split n.d.] eq. 10)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split.load_sharing" valueReference="210" description="load sharing coefficient Omega: the largest N max(P_k) / sum max(P_k) over the tooth periods so far ([Double-input split n.d.] eq. 10-12)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split.load_sharing_period" valueReference="211" description="N max(P_k) / sum max(P_k) over the last complete tooth period ([Double-input split n.d.] eq. 10)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence.load_sharing" valueReference="212" description="load sharing coefficient Omega: the largest N max(P_k) / sum max(P_k) over the tooth periods so far ([Double-input split n.d.] eq. 10-12)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence.load_sharing_period" valueReference="213" description="N max(P_k) / sum max(P_k) over the last complete tooth period ([Double-input split n.d.] eq. 10)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence.load_sharing" valueReference="214" description="load sharing coefficient Omega: the largest N max(P_k) / sum max(P_k) over the tooth periods so far ([Double-input split n.d.] eq. 10-12)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence.load_sharing_period" valueReference="215" description="N max(P_k) / sum max(P_k) over the last complete tooth period ([Double-input split n.d.] eq. 10)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="train.power_loss" valueReference="216" description="mean power the whole train lost over the last communication step: teeth friction, bearing losses and every damper" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="train.efficiency" valueReference="217" description="1 - loss / (power the ports put in), means over the last communication step, whichever way the power flows: never above 1; the ports&apos; power out over in over whole mesh cycles of steady running; 0 while no power flows in or the stored energy pays the losses" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="train.heat" valueReference="218" description="heat the train&apos;s losses made since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].frequency" valueReference="219" description="natural frequency 1 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].torsional" valueReference="220" description="fraction of the kinetic energy of mode 1 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].lateral" valueReference="221" description="fraction of the kinetic energy of mode 1 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].axial" valueReference="222" description="fraction of the kinetic energy of mode 1 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].tilt" valueReference="223" description="fraction of the kinetic energy of mode 1 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].mesh_strain" valueReference="224" description="fraction of the strain energy of mode 1 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].bearing_strain" valueReference="225" description="fraction of the strain energy of mode 1 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].part" valueReference="226" description="part with the largest share of the kinetic energy of mode 1: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].frequency" valueReference="227" description="natural frequency 2 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].torsional" valueReference="228" description="fraction of the kinetic energy of mode 2 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].lateral" valueReference="229" description="fraction of the kinetic energy of mode 2 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].axial" valueReference="230" description="fraction of the kinetic energy of mode 2 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].tilt" valueReference="231" description="fraction of the kinetic energy of mode 2 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].mesh_strain" valueReference="232" description="fraction of the strain energy of mode 2 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].bearing_strain" valueReference="233" description="fraction of the strain energy of mode 2 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].part" valueReference="234" description="part with the largest share of the kinetic energy of mode 2: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].frequency" valueReference="235" description="natural frequency 3 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].torsional" valueReference="236" description="fraction of the kinetic energy of mode 3 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].lateral" valueReference="237" description="fraction of the kinetic energy of mode 3 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].axial" valueReference="238" description="fraction of the kinetic energy of mode 3 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].tilt" valueReference="239" description="fraction of the kinetic energy of mode 3 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].mesh_strain" valueReference="240" description="fraction of the strain energy of mode 3 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].bearing_strain" valueReference="241" description="fraction of the strain energy of mode 3 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].part" valueReference="242" description="part with the largest share of the kinetic energy of mode 3: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].frequency" valueReference="243" description="natural frequency 4 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].torsional" valueReference="244" description="fraction of the kinetic energy of mode 4 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].lateral" valueReference="245" description="fraction of the kinetic energy of mode 4 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].axial" valueReference="246" description="fraction of the kinetic energy of mode 4 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].tilt" valueReference="247" description="fraction of the kinetic energy of mode 4 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].mesh_strain" valueReference="248" description="fraction of the strain energy of mode 4 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].bearing_strain" valueReference="249" description="fraction of the strain energy of mode 4 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].part" valueReference="250" description="part with the largest share of the kinetic energy of mode 4: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].frequency" valueReference="251" description="natural frequency 5 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].torsional" valueReference="252" description="fraction of the kinetic energy of mode 5 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].lateral" valueReference="253" description="fraction of the kinetic energy of mode 5 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].axial" valueReference="254" description="fraction of the kinetic energy of mode 5 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].tilt" valueReference="255" description="fraction of the kinetic energy of mode 5 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].mesh_strain" valueReference="256" description="fraction of the strain energy of mode 5 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].bearing_strain" valueReference="257" description="fraction of the strain energy of mode 5 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].part" valueReference="258" description="part with the largest share of the kinetic energy of mode 5: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].frequency" valueReference="259" description="natural frequency 6 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].torsional" valueReference="260" description="fraction of the kinetic energy of mode 6 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].lateral" valueReference="261" description="fraction of the kinetic energy of mode 6 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].axial" valueReference="262" description="fraction of the kinetic energy of mode 6 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].tilt" valueReference="263" description="fraction of the kinetic energy of mode 6 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].mesh_strain" valueReference="264" description="fraction of the strain energy of mode 6 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].bearing_strain" valueReference="265" description="fraction of the strain energy of mode 6 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].part" valueReference="266" description="part with the largest share of the kinetic energy of mode 6: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].frequency" valueReference="267" description="natural frequency 7 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].torsional" valueReference="268" description="fraction of the kinetic energy of mode 7 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].lateral" valueReference="269" description="fraction of the kinetic energy of mode 7 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].axial" valueReference="270" description="fraction of the kinetic energy of mode 7 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].tilt" valueReference="271" description="fraction of the kinetic energy of mode 7 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].mesh_strain" valueReference="272" description="fraction of the strain energy of mode 7 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].bearing_strain" valueReference="273" description="fraction of the strain energy of mode 7 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].part" valueReference="274" description="part with the largest share of the kinetic energy of mode 7: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].frequency" valueReference="275" description="natural frequency 8 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].torsional" valueReference="276" description="fraction of the kinetic energy of mode 8 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].lateral" valueReference="277" description="fraction of the kinetic energy of mode 8 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].axial" valueReference="278" description="fraction of the kinetic energy of mode 8 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].tilt" valueReference="279" description="fraction of the kinetic energy of mode 8 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].mesh_strain" valueReference="280" description="fraction of the strain energy of mode 8 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].bearing_strain" valueReference="281" description="fraction of the strain energy of mode 8 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].part" valueReference="282" description="part with the largest share of the kinetic energy of mode 8: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].frequency" valueReference="283" description="natural frequency 9 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].torsional" valueReference="284" description="fraction of the kinetic energy of mode 9 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].lateral" valueReference="285" description="fraction of the kinetic energy of mode 9 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].axial" valueReference="286" description="fraction of the kinetic energy of mode 9 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].tilt" valueReference="287" description="fraction of the kinetic energy of mode 9 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].mesh_strain" valueReference="288" description="fraction of the strain energy of mode 9 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].bearing_strain" valueReference="289" description="fraction of the strain energy of mode 9 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].part" valueReference="290" description="part with the largest share of the kinetic energy of mode 9: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].frequency" valueReference="291" description="natural frequency 10 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].torsional" valueReference="292" description="fraction of the kinetic energy of mode 10 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].lateral" valueReference="293" description="fraction of the kinetic energy of mode 10 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].axial" valueReference="294" description="fraction of the kinetic energy of mode 10 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].tilt" valueReference="295" description="fraction of the kinetic energy of mode 10 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].mesh_strain" valueReference="296" description="fraction of the strain energy of mode 10 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].bearing_strain" valueReference="297" description="fraction of the strain energy of mode 10 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].part" valueReference="298" description="part with the largest share of the kinetic energy of mode 10: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].frequency" valueReference="299" description="natural frequency 11 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].torsional" valueReference="300" description="fraction of the kinetic energy of mode 11 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].lateral" valueReference="301" description="fraction of the kinetic energy of mode 11 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].axial" valueReference="302" description="fraction of the kinetic energy of mode 11 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].tilt" valueReference="303" description="fraction of the kinetic energy of mode 11 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].mesh_strain" valueReference="304" description="fraction of the strain energy of mode 11 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].bearing_strain" valueReference="305" description="fraction of the strain energy of mode 11 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].part" valueReference="306" description="part with the largest share of the kinetic energy of mode 11: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].frequency" valueReference="307" description="natural frequency 12 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].torsional" valueReference="308" description="fraction of the kinetic energy of mode 12 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].lateral" valueReference="309" description="fraction of the kinetic energy of mode 12 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].axial" valueReference="310" description="fraction of the kinetic energy of mode 12 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].tilt" valueReference="311" description="fraction of the kinetic energy of mode 12 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].mesh_strain" valueReference="312" description="fraction of the strain energy of mode 12 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].bearing_strain" valueReference="313" description="fraction of the strain energy of mode 12 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].part" valueReference="314" description="part with the largest share of the kinetic energy of mode 12: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].frequency" valueReference="315" description="natural frequency 13 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].torsional" valueReference="316" description="fraction of the kinetic energy of mode 13 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].lateral" valueReference="317" description="fraction of the kinetic energy of mode 13 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].axial" valueReference="318" description="fraction of the kinetic energy of mode 13 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].tilt" valueReference="319" description="fraction of the kinetic energy of mode 13 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].mesh_strain" valueReference="320" description="fraction of the strain energy of mode 13 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].bearing_strain" valueReference="321" description="fraction of the strain energy of mode 13 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].part" valueReference="322" description="part with the largest share of the kinetic energy of mode 13: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].frequency" valueReference="323" description="natural frequency 14 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].torsional" valueReference="324" description="fraction of the kinetic energy of mode 14 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].lateral" valueReference="325" description="fraction of the kinetic energy of mode 14 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].axial" valueReference="326" description="fraction of the kinetic energy of mode 14 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].tilt" valueReference="327" description="fraction of the kinetic energy of mode 14 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].mesh_strain" valueReference="328" description="fraction of the strain energy of mode 14 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].bearing_strain" valueReference="329" description="fraction of the strain energy of mode 14 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].part" valueReference="330" description="part with the largest share of the kinetic energy of mode 14: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].frequency" valueReference="331" description="natural frequency 15 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].torsional" valueReference="332" description="fraction of the kinetic energy of mode 15 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].lateral" valueReference="333" description="fraction of the kinetic energy of mode 15 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].axial" valueReference="334" description="fraction of the kinetic energy of mode 15 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].tilt" valueReference="335" description="fraction of the kinetic energy of mode 15 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].mesh_strain" valueReference="336" description="fraction of the strain energy of mode 15 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].bearing_strain" valueReference="337" description="fraction of the strain energy of mode 15 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].part" valueReference="338" description="part with the largest share of the kinetic energy of mode 15: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].frequency" valueReference="339" description="natural frequency 16 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].torsional" valueReference="340" description="fraction of the kinetic energy of mode 16 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].lateral" valueReference="341" description="fraction of the kinetic energy of mode 16 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].axial" valueReference="342" description="fraction of the kinetic energy of mode 16 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].tilt" valueReference="343" description="fraction of the kinetic energy of mode 16 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].mesh_strain" valueReference="344" description="fraction of the strain energy of mode 16 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].bearing_strain" valueReference="345" description="fraction of the strain energy of mode 16 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].part" valueReference="346" description="part with the largest share of the kinetic energy of mode 16: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].frequency" valueReference="347" description="natural frequency 17 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].torsional" valueReference="348" description="fraction of the kinetic energy of mode 17 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].lateral" valueReference="349" description="fraction of the kinetic energy of mode 17 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].axial" valueReference="350" description="fraction of the kinetic energy of mode 17 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].tilt" valueReference="351" description="fraction of the kinetic energy of mode 17 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].mesh_strain" valueReference="352" description="fraction of the strain energy of mode 17 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].bearing_strain" valueReference="353" description="fraction of the strain energy of mode 17 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].part" valueReference="354" description="part with the largest share of the kinetic energy of mode 17: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].frequency" valueReference="355" description="natural frequency 18 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].torsional" valueReference="356" description="fraction of the kinetic energy of mode 18 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].lateral" valueReference="357" description="fraction of the kinetic energy of mode 18 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].axial" valueReference="358" description="fraction of the kinetic energy of mode 18 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].tilt" valueReference="359" description="fraction of the kinetic energy of mode 18 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].mesh_strain" valueReference="360" description="fraction of the strain energy of mode 18 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].bearing_strain" valueReference="361" description="fraction of the strain energy of mode 18 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].part" valueReference="362" description="part with the largest share of the kinetic energy of mode 18: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].frequency" valueReference="363" description="natural frequency 19 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].torsional" valueReference="364" description="fraction of the kinetic energy of mode 19 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].lateral" valueReference="365" description="fraction of the kinetic energy of mode 19 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].axial" valueReference="366" description="fraction of the kinetic energy of mode 19 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].tilt" valueReference="367" description="fraction of the kinetic energy of mode 19 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].mesh_strain" valueReference="368" description="fraction of the strain energy of mode 19 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].bearing_strain" valueReference="369" description="fraction of the strain energy of mode 19 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].part" valueReference="370" description="part with the largest share of the kinetic energy of mode 19: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].frequency" valueReference="371" description="natural frequency 20 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].torsional" valueReference="372" description="fraction of the kinetic energy of mode 20 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].lateral" valueReference="373" description="fraction of the kinetic energy of mode 20 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].axial" valueReference="374" description="fraction of the kinetic energy of mode 20 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].tilt" valueReference="375" description="fraction of the kinetic energy of mode 20 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].mesh_strain" valueReference="376" description="fraction of the strain energy of mode 20 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].bearing_strain" valueReference="377" description="fraction of the strain energy of mode 20 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].part" valueReference="378" description="part with the largest share of the kinetic energy of mode 20: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].frequency" valueReference="379" description="natural frequency 21 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].torsional" valueReference="380" description="fraction of the kinetic energy of mode 21 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].lateral" valueReference="381" description="fraction of the kinetic energy of mode 21 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].axial" valueReference="382" description="fraction of the kinetic energy of mode 21 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].tilt" valueReference="383" description="fraction of the kinetic energy of mode 21 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].mesh_strain" valueReference="384" description="fraction of the strain energy of mode 21 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].bearing_strain" valueReference="385" description="fraction of the strain energy of mode 21 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].part" valueReference="386" description="part with the largest share of the kinetic energy of mode 21: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].frequency" valueReference="387" description="natural frequency 22 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].torsional" valueReference="388" description="fraction of the kinetic energy of mode 22 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].lateral" valueReference="389" description="fraction of the kinetic energy of mode 22 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].axial" valueReference="390" description="fraction of the kinetic energy of mode 22 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].tilt" valueReference="391" description="fraction of the kinetic energy of mode 22 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].mesh_strain" valueReference="392" description="fraction of the strain energy of mode 22 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].bearing_strain" valueReference="393" description="fraction of the strain energy of mode 22 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].part" valueReference="394" description="part with the largest share of the kinetic energy of mode 22: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].frequency" valueReference="395" description="natural frequency 23 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].torsional" valueReference="396" description="fraction of the kinetic energy of mode 23 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].lateral" valueReference="397" description="fraction of the kinetic energy of mode 23 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].axial" valueReference="398" description="fraction of the kinetic energy of mode 23 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].tilt" valueReference="399" description="fraction of the kinetic energy of mode 23 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].mesh_strain" valueReference="400" description="fraction of the strain energy of mode 23 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].bearing_strain" valueReference="401" description="fraction of the strain energy of mode 23 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].part" valueReference="402" description="part with the largest share of the kinetic energy of mode 23: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].frequency" valueReference="403" description="natural frequency 24 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].torsional" valueReference="404" description="fraction of the kinetic energy of mode 24 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].lateral" valueReference="405" description="fraction of the kinetic energy of mode 24 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].axial" valueReference="406" description="fraction of the kinetic energy of mode 24 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].tilt" valueReference="407" description="fraction of the kinetic energy of mode 24 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].mesh_strain" valueReference="408" description="fraction of the strain energy of mode 24 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].bearing_strain" valueReference="409" description="fraction of the strain energy of mode 24 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].part" valueReference="410" description="part with the largest share of the kinetic energy of mode 24: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].frequency" valueReference="411" description="natural frequency 25 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].torsional" valueReference="412" description="fraction of the kinetic energy of mode 25 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].lateral" valueReference="413" description="fraction of the kinetic energy of mode 25 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].axial" valueReference="414" description="fraction of the kinetic energy of mode 25 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].tilt" valueReference="415" description="fraction of the kinetic energy of mode 25 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].mesh_strain" valueReference="416" description="fraction of the strain energy of mode 25 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].bearing_strain" valueReference="417" description="fraction of the strain energy of mode 25 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].part" valueReference="418" description="part with the largest share of the kinetic energy of mode 25: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].frequency" valueReference="419" description="natural frequency 26 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].torsional" valueReference="420" description="fraction of the kinetic energy of mode 26 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].lateral" valueReference="421" description="fraction of the kinetic energy of mode 26 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].axial" valueReference="422" description="fraction of the kinetic energy of mode 26 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].tilt" valueReference="423" description="fraction of the kinetic energy of mode 26 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].mesh_strain" valueReference="424" description="fraction of the strain energy of mode 26 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].bearing_strain" valueReference="425" description="fraction of the strain energy of mode 26 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].part" valueReference="426" description="part with the largest share of the kinetic energy of mode 26: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].frequency" valueReference="427" description="natural frequency 27 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].torsional" valueReference="428" description="fraction of the kinetic energy of mode 27 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].lateral" valueReference="429" description="fraction of the kinetic energy of mode 27 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].axial" valueReference="430" description="fraction of the kinetic energy of mode 27 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].tilt" valueReference="431" description="fraction of the kinetic energy of mode 27 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].mesh_strain" valueReference="432" description="fraction of the strain energy of mode 27 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].bearing_strain" valueReference="433" description="fraction of the strain energy of mode 27 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].part" valueReference="434" description="part with the largest share of the kinetic energy of mode 27: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].frequency" valueReference="435" description="natural frequency 28 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].torsional" valueReference="436" description="fraction of the kinetic energy of mode 28 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].lateral" valueReference="437" description="fraction of the kinetic energy of mode 28 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].axial" valueReference="438" description="fraction of the kinetic energy of mode 28 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].tilt" valueReference="439" description="fraction of the kinetic energy of mode 28 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].mesh_strain" valueReference="440" description="fraction of the strain energy of mode 28 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].bearing_strain" valueReference="441" description="fraction of the strain energy of mode 28 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].part" valueReference="442" description="part with the largest share of the kinetic energy of mode 28: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].frequency" valueReference="443" description="natural frequency 29 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].torsional" valueReference="444" description="fraction of the kinetic energy of mode 29 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].lateral" valueReference="445" description="fraction of the kinetic energy of mode 29 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].axial" valueReference="446" description="fraction of the kinetic energy of mode 29 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].tilt" valueReference="447" description="fraction of the kinetic energy of mode 29 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].mesh_strain" valueReference="448" description="fraction of the strain energy of mode 29 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].bearing_strain" valueReference="449" description="fraction of the strain energy of mode 29 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].part" valueReference="450" description="part with the largest share of the kinetic energy of mode 29: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].frequency" valueReference="451" description="natural frequency 30 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].torsional" valueReference="452" description="fraction of the kinetic energy of mode 30 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].lateral" valueReference="453" description="fraction of the kinetic energy of mode 30 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].axial" valueReference="454" description="fraction of the kinetic energy of mode 30 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].tilt" valueReference="455" description="fraction of the kinetic energy of mode 30 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].mesh_strain" valueReference="456" description="fraction of the strain energy of mode 30 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].bearing_strain" valueReference="457" description="fraction of the strain energy of mode 30 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].part" valueReference="458" description="part with the largest share of the kinetic energy of mode 30: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].frequency" valueReference="459" description="natural frequency 31 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].torsional" valueReference="460" description="fraction of the kinetic energy of mode 31 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].lateral" valueReference="461" description="fraction of the kinetic energy of mode 31 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].axial" valueReference="462" description="fraction of the kinetic energy of mode 31 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].tilt" valueReference="463" description="fraction of the kinetic energy of mode 31 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].mesh_strain" valueReference="464" description="fraction of the strain energy of mode 31 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].bearing_strain" valueReference="465" description="fraction of the strain energy of mode 31 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].part" valueReference="466" description="part with the largest share of the kinetic energy of mode 31: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].frequency" valueReference="467" description="natural frequency 32 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].torsional" valueReference="468" description="fraction of the kinetic energy of mode 32 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].lateral" valueReference="469" description="fraction of the kinetic energy of mode 32 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].axial" valueReference="470" description="fraction of the kinetic energy of mode 32 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].tilt" valueReference="471" description="fraction of the kinetic energy of mode 32 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].mesh_strain" valueReference="472" description="fraction of the strain energy of mode 32 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].bearing_strain" valueReference="473" description="fraction of the strain energy of mode 32 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].part" valueReference="474" description="part with the largest share of the kinetic energy of mode 32: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].frequency" valueReference="475" description="natural frequency 33 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].torsional" valueReference="476" description="fraction of the kinetic energy of mode 33 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].lateral" valueReference="477" description="fraction of the kinetic energy of mode 33 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].axial" valueReference="478" description="fraction of the kinetic energy of mode 33 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].tilt" valueReference="479" description="fraction of the kinetic energy of mode 33 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].mesh_strain" valueReference="480" description="fraction of the strain energy of mode 33 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].bearing_strain" valueReference="481" description="fraction of the strain energy of mode 33 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].part" valueReference="482" description="part with the largest share of the kinetic energy of mode 33: 1 = input_pinion, 2 = right_face, 3 = left_face, 4 = right_split_pinion, 5 = left_split_pinion, 6 = right_1_spur, 7 = right_2_spur, 8 = left_1_spur, 9 = left_2_spur, 10 = right_1_pinion, 11 = right_2_pinion, 12 = left_1_pinion, 13 = left_2_pinion, 14 = output, 15 = input, 16 = output_shaft" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="input_pinion.base_radius" valueReference="483" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_face.base_radius" valueReference="484" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_face.base_radius" valueReference="485" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_pinion.base_radius" valueReference="486" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_pinion.base_radius" valueReference="487" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.base_radius" valueReference="488" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.base_radius" valueReference="489" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.base_radius" valueReference="490" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.base_radius" valueReference="491" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_pinion.base_radius" valueReference="492" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_pinion.base_radius" valueReference="493" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_pinion.base_radius" valueReference="494" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_pinion.base_radius" valueReference="495" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="output.base_radius" valueReference="496" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.base_helix_angle" valueReference="497" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.contact_ratio" valueReference="498" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.transverse_contact_ratio" valueReference="499" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.overlap_ratio" valueReference="500" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.working_pressure_angle" valueReference="501" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.base_helix_angle" valueReference="502" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.contact_ratio" valueReference="503" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.transverse_contact_ratio" valueReference="504" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.overlap_ratio" valueReference="505" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.working_pressure_angle" valueReference="506" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.base_helix_angle" valueReference="507" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.contact_ratio" valueReference="508" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.transverse_contact_ratio" valueReference="509" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.overlap_ratio" valueReference="510" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.working_pressure_angle" valueReference="511" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.base_helix_angle" valueReference="512" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.contact_ratio" valueReference="513" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.transverse_contact_ratio" valueReference="514" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.overlap_ratio" valueReference="515" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.working_pressure_angle" valueReference="516" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.base_helix_angle" valueReference="517" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.contact_ratio" valueReference="518" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.transverse_contact_ratio" valueReference="519" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.overlap_ratio" valueReference="520" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.working_pressure_angle" valueReference="521" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.base_helix_angle" valueReference="522" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.contact_ratio" valueReference="523" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.transverse_contact_ratio" valueReference="524" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.overlap_ratio" valueReference="525" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.working_pressure_angle" valueReference="526" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.base_helix_angle" valueReference="527" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.contact_ratio" valueReference="528" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.transverse_contact_ratio" valueReference="529" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.overlap_ratio" valueReference="530" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.working_pressure_angle" valueReference="531" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.base_helix_angle" valueReference="532" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.contact_ratio" valueReference="533" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.transverse_contact_ratio" valueReference="534" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.overlap_ratio" valueReference="535" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.working_pressure_angle" valueReference="536" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.base_helix_angle" valueReference="537" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.contact_ratio" valueReference="538" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.transverse_contact_ratio" valueReference="539" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.overlap_ratio" valueReference="540" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.working_pressure_angle" valueReference="541" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.base_helix_angle" valueReference="542" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.contact_ratio" valueReference="543" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.transverse_contact_ratio" valueReference="544" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.overlap_ratio" valueReference="545" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.working_pressure_angle" valueReference="546" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="input_pinion.teeth" valueReference="547" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="25"/>
    </ScalarVariable>
    <ScalarVariable name="input_pinion.normal_module" valueReference="548" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="3e-3"/>
    </ScalarVariable>
    <ScalarVariable name="input_pinion.normal_pressure_angle" valueReference="549" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.4363323129985824"/>
    </ScalarVariable>
    <ScalarVariable name="input_pinion.helix_angle" valueReference="550" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input_pinion.face_width" valueReference="551" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.04"/>
    </ScalarVariable>
    <ScalarVariable name="input_pinion.profile_shift" valueReference="552" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input_pinion.addendum_coefficient" valueReference="553" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="input_pinion.dedendum_coefficient" valueReference="554" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="input_pinion.mass" valueReference="555" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="input_pinion.inertia" valueReference="556" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_face.teeth" valueReference="557" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_face.normal_module" valueReference="558" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="3e-3"/>
    </ScalarVariable>
    <ScalarVariable name="right_face.normal_pressure_angle" valueReference="559" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.4363323129985824"/>
    </ScalarVariable>
    <ScalarVariable name="right_face.helix_angle" valueReference="560" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_face.face_width" valueReference="561" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.04"/>
    </ScalarVariable>
    <ScalarVariable name="right_face.profile_shift" valueReference="562" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_face.addendum_coefficient" valueReference="563" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_face.dedendum_coefficient" valueReference="564" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="right_face.mass" valueReference="565" description="mass of the gear&apos;s body (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="6"/>
    </ScalarVariable>
    <ScalarVariable name="right_face.inertia" valueReference="566" description="polar moment of inertia (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="0.09"/>
    </ScalarVariable>
    <ScalarVariable name="left_face.teeth" valueReference="567" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_face.normal_module" valueReference="568" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="3e-3"/>
    </ScalarVariable>
    <ScalarVariable name="left_face.normal_pressure_angle" valueReference="569" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.4363323129985824"/>
    </ScalarVariable>
    <ScalarVariable name="left_face.helix_angle" valueReference="570" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_face.face_width" valueReference="571" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.04"/>
    </ScalarVariable>
    <ScalarVariable name="left_face.profile_shift" valueReference="572" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_face.addendum_coefficient" valueReference="573" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_face.dedendum_coefficient" valueReference="574" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="left_face.mass" valueReference="575" description="mass of the gear&apos;s body (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="6"/>
    </ScalarVariable>
    <ScalarVariable name="left_face.inertia" valueReference="576" description="polar moment of inertia (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="0.09"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_pinion.teeth" valueReference="577" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="27"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_pinion.normal_module" valueReference="578" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_pinion.normal_pressure_angle" valueReference="579" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_pinion.helix_angle" valueReference="580" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_pinion.face_width" valueReference="581" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_pinion.profile_shift" valueReference="582" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_pinion.addendum_coefficient" valueReference="583" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_pinion.dedendum_coefficient" valueReference="584" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_pinion.mass" valueReference="585" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_pinion.inertia" valueReference="586" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_pinion.teeth" valueReference="587" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="27"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_pinion.normal_module" valueReference="588" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_pinion.normal_pressure_angle" valueReference="589" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_pinion.helix_angle" valueReference="590" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_pinion.face_width" valueReference="591" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_pinion.profile_shift" valueReference="592" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_pinion.addendum_coefficient" valueReference="593" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_pinion.dedendum_coefficient" valueReference="594" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_pinion.mass" valueReference="595" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_pinion.inertia" valueReference="596" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.teeth" valueReference="597" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="60"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.normal_module" valueReference="598" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.normal_pressure_angle" valueReference="599" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.helix_angle" valueReference="600" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.face_width" valueReference="601" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.profile_shift" valueReference="602" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.addendum_coefficient" valueReference="603" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.dedendum_coefficient" valueReference="604" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.mass" valueReference="605" description="mass of the gear&apos;s body (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.inertia" valueReference="606" description="polar moment of inertia (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.teeth" valueReference="607" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="60"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.normal_module" valueReference="608" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.normal_pressure_angle" valueReference="609" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.helix_angle" valueReference="610" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.face_width" valueReference="611" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.profile_shift" valueReference="612" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.addendum_coefficient" valueReference="613" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.dedendum_coefficient" valueReference="614" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.mass" valueReference="615" description="mass of the gear&apos;s body (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.inertia" valueReference="616" description="polar moment of inertia (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.teeth" valueReference="617" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="60"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.normal_module" valueReference="618" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.normal_pressure_angle" valueReference="619" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.helix_angle" valueReference="620" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.face_width" valueReference="621" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.profile_shift" valueReference="622" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.addendum_coefficient" valueReference="623" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.dedendum_coefficient" valueReference="624" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.mass" valueReference="625" description="mass of the gear&apos;s body (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.inertia" valueReference="626" description="polar moment of inertia (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.teeth" valueReference="627" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="60"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.normal_module" valueReference="628" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.normal_pressure_angle" valueReference="629" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.helix_angle" valueReference="630" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.face_width" valueReference="631" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.profile_shift" valueReference="632" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.addendum_coefficient" valueReference="633" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.dedendum_coefficient" valueReference="634" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.mass" valueReference="635" description="mass of the gear&apos;s body (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.inertia" valueReference="636" description="polar moment of inertia (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_pinion.teeth" valueReference="637" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="25"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_pinion.normal_module" valueReference="638" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="4e-3"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_pinion.normal_pressure_angle" valueReference="639" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_pinion.helix_angle" valueReference="640" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_pinion.face_width" valueReference="641" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.06"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_pinion.profile_shift" valueReference="642" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_pinion.addendum_coefficient" valueReference="643" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_pinion.dedendum_coefficient" valueReference="644" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_pinion.mass" valueReference="645" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_pinion.inertia" valueReference="646" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_pinion.teeth" valueReference="647" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="25"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_pinion.normal_module" valueReference="648" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="4e-3"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_pinion.normal_pressure_angle" valueReference="649" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_pinion.helix_angle" valueReference="650" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_pinion.face_width" valueReference="651" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.06"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_pinion.profile_shift" valueReference="652" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_pinion.addendum_coefficient" valueReference="653" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_pinion.dedendum_coefficient" valueReference="654" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_pinion.mass" valueReference="655" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_pinion.inertia" valueReference="656" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_pinion.teeth" valueReference="657" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="25"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_pinion.normal_module" valueReference="658" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="4e-3"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_pinion.normal_pressure_angle" valueReference="659" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_pinion.helix_angle" valueReference="660" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_pinion.face_width" valueReference="661" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.06"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_pinion.profile_shift" valueReference="662" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_pinion.addendum_coefficient" valueReference="663" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_pinion.dedendum_coefficient" valueReference="664" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_pinion.mass" valueReference="665" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_pinion.inertia" valueReference="666" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_pinion.teeth" valueReference="667" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="25"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_pinion.normal_module" valueReference="668" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="4e-3"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_pinion.normal_pressure_angle" valueReference="669" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_pinion.helix_angle" valueReference="670" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_pinion.face_width" valueReference="671" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.06"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_pinion.profile_shift" valueReference="672" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_pinion.addendum_coefficient" valueReference="673" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_pinion.dedendum_coefficient" valueReference="674" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_pinion.mass" valueReference="675" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_pinion.inertia" valueReference="676" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="output.teeth" valueReference="677" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="output.normal_module" valueReference="678" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="4e-3"/>
    </ScalarVariable>
    <ScalarVariable name="output.normal_pressure_angle" valueReference="679" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="output.helix_angle" valueReference="680" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="output.face_width" valueReference="681" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.06"/>
    </ScalarVariable>
    <ScalarVariable name="output.profile_shift" valueReference="682" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="output.addendum_coefficient" valueReference="683" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="output.dedendum_coefficient" valueReference="684" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="output.mass" valueReference="685" description="mass of the gear&apos;s body (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="15"/>
    </ScalarVariable>
    <ScalarVariable name="output.inertia" valueReference="686" description="polar moment of inertia (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="0.35"/>
    </ScalarVariable>
    <ScalarVariable name="input_bearing.kx" valueReference="687" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="input_bearing.kz" valueReference="688" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="input_bearing.damping_ratio" valueReference="689" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="input_bearing.drag_torque" valueReference="690" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input_bearing.friction_coefficient" valueReference="691" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input_bearing.mean_diameter" valueReference="692" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_bearing.kx" valueReference="693" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_bearing.ky" valueReference="694" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_bearing.kz" valueReference="695" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="3e8"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_bearing.damping_ratio" valueReference="696" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_bearing.drag_torque" valueReference="697" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_bearing.friction_coefficient" valueReference="698" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_bearing.mean_diameter" valueReference="699" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_bearing.kx" valueReference="700" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_bearing.ky" valueReference="701" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_bearing.kz" valueReference="702" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="3e8"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_bearing.damping_ratio" valueReference="703" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_bearing.drag_torque" valueReference="704" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_bearing.friction_coefficient" valueReference="705" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_bearing.mean_diameter" valueReference="706" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_bearing.kx" valueReference="707" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_bearing.ky" valueReference="708" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_bearing.damping_ratio" valueReference="709" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_bearing.drag_torque" valueReference="710" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_bearing.friction_coefficient" valueReference="711" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_bearing.mean_diameter" valueReference="712" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_bearing.kx" valueReference="713" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_bearing.ky" valueReference="714" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_bearing.damping_ratio" valueReference="715" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_bearing.drag_torque" valueReference="716" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_bearing.friction_coefficient" valueReference="717" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_bearing.mean_diameter" valueReference="718" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_bearing.kx" valueReference="719" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_bearing.ky" valueReference="720" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_bearing.damping_ratio" valueReference="721" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_bearing.drag_torque" valueReference="722" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_bearing.friction_coefficient" valueReference="723" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_bearing.mean_diameter" valueReference="724" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_bearing.kx" valueReference="725" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_bearing.ky" valueReference="726" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_bearing.damping_ratio" valueReference="727" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_bearing.drag_torque" valueReference="728" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_bearing.friction_coefficient" valueReference="729" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_bearing.mean_diameter" valueReference="730" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="output_bearing.kx" valueReference="731" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="output_bearing.ky" valueReference="732" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="output_bearing.damping_ratio" valueReference="733" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="output_bearing.drag_torque" valueReference="734" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="output_bearing.friction_coefficient" valueReference="735" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="output_bearing.mean_diameter" valueReference="736" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_torsion.k" valueReference="737" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="5e5"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_torsion.damping_ratio" valueReference="738" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_torsion.k" valueReference="739" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="5e5"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_torsion.damping_ratio" valueReference="740" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_shaft.k" valueReference="741" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="2e5"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_shaft.damping_ratio" valueReference="742" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_shaft.k" valueReference="743" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="2e5"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_shaft.damping_ratio" valueReference="744" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_shaft.k" valueReference="745" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="2e5"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_shaft.damping_ratio" valueReference="746" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_shaft.k" valueReference="747" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="2e5"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_shaft.damping_ratio" valueReference="748" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.installation_angle" valueReference="749" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.center_distance" valueReference="750" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.k_mean" valueReference="751" description="mean normal-plane mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5.6e8"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.k_scale" valueReference="752" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.ripple_scale" valueReference="753" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.te_scale" valueReference="754" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.te_amplitude" valueReference="755" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.te_phase" valueReference="756" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.ste_mean" valueReference="757" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.damping_ratio" valueReference="758" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.backlash" valueReference="759" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.friction_coefficient" valueReference="760" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.oil_viscosity" valueReference="761" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.roughness" valueReference="762" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.lubricant_factor" valueReference="763" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.phase" valueReference="764" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.installation_angle" valueReference="765" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="4.71238898038469"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.center_distance" valueReference="766" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.k_mean" valueReference="767" description="mean normal-plane mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5.6e8"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.k_scale" valueReference="768" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.ripple_scale" valueReference="769" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.te_scale" valueReference="770" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.te_amplitude" valueReference="771" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.te_phase" valueReference="772" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.ste_mean" valueReference="773" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.damping_ratio" valueReference="774" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.backlash" valueReference="775" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.friction_coefficient" valueReference="776" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.oil_viscosity" valueReference="777" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.roughness" valueReference="778" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.lubricant_factor" valueReference="779" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.phase" valueReference="780" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.installation_angle" valueReference="781" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0.02621135470645084"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.center_distance" valueReference="782" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.k_mean" valueReference="783" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.k_scale" valueReference="784" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.ripple_scale" valueReference="785" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.te_scale" valueReference="786" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.te_amplitude" valueReference="787" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.te_phase" valueReference="788" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.ste_mean" valueReference="789" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.damping_ratio" valueReference="790" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.backlash" valueReference="791" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.friction_coefficient" valueReference="792" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.oil_viscosity" valueReference="793" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.roughness" valueReference="794" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.lubricant_factor" valueReference="795" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.phase" valueReference="796" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.installation_angle" valueReference="797" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="-0.8377754942497981"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.center_distance" valueReference="798" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.k_mean" valueReference="799" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.k_scale" valueReference="800" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.ripple_scale" valueReference="801" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.te_scale" valueReference="802" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.te_amplitude" valueReference="803" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.te_phase" valueReference="804" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.ste_mean" valueReference="805" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.damping_ratio" valueReference="806" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.backlash" valueReference="807" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.friction_coefficient" valueReference="808" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.oil_viscosity" valueReference="809" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.roughness" valueReference="810" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.lubricant_factor" valueReference="811" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.phase" valueReference="812" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.installation_angle" valueReference="813" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="-0.02621135470645084"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.center_distance" valueReference="814" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.k_mean" valueReference="815" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.k_scale" valueReference="816" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.ripple_scale" valueReference="817" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.te_scale" valueReference="818" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.te_amplitude" valueReference="819" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.te_phase" valueReference="820" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.ste_mean" valueReference="821" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.damping_ratio" valueReference="822" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.backlash" valueReference="823" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.friction_coefficient" valueReference="824" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.oil_viscosity" valueReference="825" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.roughness" valueReference="826" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.lubricant_factor" valueReference="827" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.phase" valueReference="828" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.installation_angle" valueReference="829" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0.8377754942497981"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.center_distance" valueReference="830" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.k_mean" valueReference="831" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.k_scale" valueReference="832" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.ripple_scale" valueReference="833" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.te_scale" valueReference="834" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.te_amplitude" valueReference="835" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.te_phase" valueReference="836" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.ste_mean" valueReference="837" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.damping_ratio" valueReference="838" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.backlash" valueReference="839" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.friction_coefficient" valueReference="840" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.oil_viscosity" valueReference="841" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.roughness" valueReference="842" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.lubricant_factor" valueReference="843" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.phase" valueReference="844" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.installation_angle" valueReference="845" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="-0.66360559753478"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.center_distance" valueReference="846" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.k_mean" valueReference="847" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.k_scale" valueReference="848" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.ripple_scale" valueReference="849" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.te_scale" valueReference="850" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.te_amplitude" valueReference="851" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.te_phase" valueReference="852" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.ste_mean" valueReference="853" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.damping_ratio" valueReference="854" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.backlash" valueReference="855" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.friction_coefficient" valueReference="856" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.oil_viscosity" valueReference="857" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.roughness" valueReference="858" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.lubricant_factor" valueReference="859" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.phase" valueReference="860" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.installation_angle" valueReference="861" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="-0.1479567966793153"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.center_distance" valueReference="862" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.k_mean" valueReference="863" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.k_scale" valueReference="864" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.ripple_scale" valueReference="865" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.te_scale" valueReference="866" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.te_amplitude" valueReference="867" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.te_phase" valueReference="868" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.ste_mean" valueReference="869" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.damping_ratio" valueReference="870" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.backlash" valueReference="871" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.friction_coefficient" valueReference="872" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.oil_viscosity" valueReference="873" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.roughness" valueReference="874" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.lubricant_factor" valueReference="875" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.phase" valueReference="876" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.installation_angle" valueReference="877" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0.66360559753478"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.center_distance" valueReference="878" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.k_mean" valueReference="879" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.k_scale" valueReference="880" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.ripple_scale" valueReference="881" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.te_scale" valueReference="882" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.te_amplitude" valueReference="883" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.te_phase" valueReference="884" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.ste_mean" valueReference="885" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.damping_ratio" valueReference="886" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.backlash" valueReference="887" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.friction_coefficient" valueReference="888" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.oil_viscosity" valueReference="889" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.roughness" valueReference="890" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.lubricant_factor" valueReference="891" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.phase" valueReference="892" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.installation_angle" valueReference="893" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0.1479567966793153"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.center_distance" valueReference="894" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.k_mean" valueReference="895" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.k_scale" valueReference="896" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.ripple_scale" valueReference="897" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.te_scale" valueReference="898" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.te_amplitude" valueReference="899" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.te_phase" valueReference="900" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.ste_mean" valueReference="901" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.damping_ratio" valueReference="902" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.backlash" valueReference="903" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.friction_coefficient" valueReference="904" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.oil_viscosity" valueReference="905" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.roughness" valueReference="906" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.lubricant_factor" valueReference="907" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.phase" valueReference="908" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input.shaft_k" valueReference="909" description="torsional stiffness of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="5e4"/>
    </ScalarVariable>
    <ScalarVariable name="input.shaft_damping_ratio" valueReference="910" description="damping ratio of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="output_shaft.inertia" valueReference="911" description="inertia of the port node" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="output_shaft.shaft_k" valueReference="912" description="torsional stiffness of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="2e6"/>
    </ScalarVariable>
    <ScalarVariable name="output_shaft.shaft_damping_ratio" valueReference="913" description="damping ratio of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="solver.tolerance" valueReference="914" description="relative tolerance of the error-controlled integrator" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-14" max="0.01" start="1e-4"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method" valueReference="915" description="integration method: 1 Dormand-Prince 5(4) (explicit, the default), 2 TR-BDF2 (implicit, L-stable: for very stiff bearings), 3 ARK4(3)6L implicit-explicit (the mean-stiffness system implicit: for trains whose stiff modes set the step)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="input.reaction_torque" valueReference="916" description="torque the train applies through port input to what drives it, -input.torque: the torque input of a torque-driven port of another FMU connected to this one (the OSP port group of input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="output_shaft.shaft_torque" valueReference="917" description="torque the shaft of torque-driven port output_shaft applies to the train, in the sense of output_shaft.torque: the input torque less what the port node&apos;s inertia takes (a motor&apos;s shaft torque)" causality="output" variability="continuous" initial="calculated">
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
      <Unknown index="188" dependencies="" dependenciesKind=""/>
      <Unknown index="189" dependencies="" dependenciesKind=""/>
      <Unknown index="190" dependencies="" dependenciesKind=""/>
      <Unknown index="191" dependencies="" dependenciesKind=""/>
      <Unknown index="192" dependencies="" dependenciesKind=""/>
      <Unknown index="193" dependencies="" dependenciesKind=""/>
      <Unknown index="194" dependencies="" dependenciesKind=""/>
      <Unknown index="195" dependencies="" dependenciesKind=""/>
      <Unknown index="196" dependencies="" dependenciesKind=""/>
      <Unknown index="197" dependencies="" dependenciesKind=""/>
      <Unknown index="198" dependencies="" dependenciesKind=""/>
      <Unknown index="199" dependencies="" dependenciesKind=""/>
      <Unknown index="200" dependencies="" dependenciesKind=""/>
      <Unknown index="201" dependencies="" dependenciesKind=""/>
      <Unknown index="202" dependencies="" dependenciesKind=""/>
      <Unknown index="203" dependencies="" dependenciesKind=""/>
      <Unknown index="204" dependencies="" dependenciesKind=""/>
      <Unknown index="205" dependencies="" dependenciesKind=""/>
      <Unknown index="206" dependencies="" dependenciesKind=""/>
      <Unknown index="207" dependencies="" dependenciesKind=""/>
      <Unknown index="208" dependencies="" dependenciesKind=""/>
      <Unknown index="209" dependencies="" dependenciesKind=""/>
      <Unknown index="210" dependencies="" dependenciesKind=""/>
      <Unknown index="211" dependencies="" dependenciesKind=""/>
      <Unknown index="212" dependencies="" dependenciesKind=""/>
      <Unknown index="213" dependencies="" dependenciesKind=""/>
      <Unknown index="214" dependencies="" dependenciesKind=""/>
      <Unknown index="215" dependencies="" dependenciesKind=""/>
      <Unknown index="216" dependencies="" dependenciesKind=""/>
      <Unknown index="217" dependencies="" dependenciesKind=""/>
      <Unknown index="218" dependencies="" dependenciesKind=""/>
      <Unknown index="219" dependencies="" dependenciesKind=""/>
      <Unknown index="917" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="918" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="3" dependencies="" dependenciesKind=""/>
      <Unknown index="4" dependencies="" dependenciesKind=""/>
      <Unknown index="6" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="7" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="8" dependencies="" dependenciesKind=""/>
      <Unknown index="9" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="10" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="11" dependencies="" dependenciesKind=""/>
      <Unknown index="12" dependencies="" dependenciesKind=""/>
      <Unknown index="13" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="14" dependencies="" dependenciesKind=""/>
      <Unknown index="15" dependencies="" dependenciesKind=""/>
      <Unknown index="16" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="17" dependencies="" dependenciesKind=""/>
      <Unknown index="18" dependencies="" dependenciesKind=""/>
      <Unknown index="19" dependencies="" dependenciesKind=""/>
      <Unknown index="20" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="21" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="22" dependencies="" dependenciesKind=""/>
      <Unknown index="23" dependencies="" dependenciesKind=""/>
      <Unknown index="24" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="25" dependencies="" dependenciesKind=""/>
      <Unknown index="26" dependencies="" dependenciesKind=""/>
      <Unknown index="27" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="28" dependencies="" dependenciesKind=""/>
      <Unknown index="29" dependencies="" dependenciesKind=""/>
      <Unknown index="30" dependencies="" dependenciesKind=""/>
      <Unknown index="31" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="32" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="33" dependencies="" dependenciesKind=""/>
      <Unknown index="34" dependencies="" dependenciesKind=""/>
      <Unknown index="35" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="36" dependencies="" dependenciesKind=""/>
      <Unknown index="37" dependencies="" dependenciesKind=""/>
      <Unknown index="38" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="39" dependencies="" dependenciesKind=""/>
      <Unknown index="40" dependencies="" dependenciesKind=""/>
      <Unknown index="41" dependencies="" dependenciesKind=""/>
      <Unknown index="42" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="43" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="44" dependencies="" dependenciesKind=""/>
      <Unknown index="45" dependencies="" dependenciesKind=""/>
      <Unknown index="46" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="47" dependencies="" dependenciesKind=""/>
      <Unknown index="48" dependencies="" dependenciesKind=""/>
      <Unknown index="49" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="50" dependencies="" dependenciesKind=""/>
      <Unknown index="51" dependencies="" dependenciesKind=""/>
      <Unknown index="52" dependencies="" dependenciesKind=""/>
      <Unknown index="53" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="54" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="55" dependencies="" dependenciesKind=""/>
      <Unknown index="56" dependencies="" dependenciesKind=""/>
      <Unknown index="57" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="58" dependencies="" dependenciesKind=""/>
      <Unknown index="59" dependencies="" dependenciesKind=""/>
      <Unknown index="60" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="61" dependencies="" dependenciesKind=""/>
      <Unknown index="62" dependencies="" dependenciesKind=""/>
      <Unknown index="63" dependencies="" dependenciesKind=""/>
      <Unknown index="64" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="65" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="66" dependencies="" dependenciesKind=""/>
      <Unknown index="67" dependencies="" dependenciesKind=""/>
      <Unknown index="68" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="69" dependencies="" dependenciesKind=""/>
      <Unknown index="70" dependencies="" dependenciesKind=""/>
      <Unknown index="71" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="72" dependencies="" dependenciesKind=""/>
      <Unknown index="73" dependencies="" dependenciesKind=""/>
      <Unknown index="74" dependencies="" dependenciesKind=""/>
      <Unknown index="75" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="76" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="77" dependencies="" dependenciesKind=""/>
      <Unknown index="78" dependencies="" dependenciesKind=""/>
      <Unknown index="79" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="80" dependencies="" dependenciesKind=""/>
      <Unknown index="81" dependencies="" dependenciesKind=""/>
      <Unknown index="82" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="83" dependencies="" dependenciesKind=""/>
      <Unknown index="84" dependencies="" dependenciesKind=""/>
      <Unknown index="85" dependencies="" dependenciesKind=""/>
      <Unknown index="86" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="87" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="88" dependencies="" dependenciesKind=""/>
      <Unknown index="89" dependencies="" dependenciesKind=""/>
      <Unknown index="90" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="91" dependencies="" dependenciesKind=""/>
      <Unknown index="92" dependencies="" dependenciesKind=""/>
      <Unknown index="93" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="94" dependencies="" dependenciesKind=""/>
      <Unknown index="95" dependencies="" dependenciesKind=""/>
      <Unknown index="96" dependencies="" dependenciesKind=""/>
      <Unknown index="97" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="98" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="99" dependencies="" dependenciesKind=""/>
      <Unknown index="100" dependencies="" dependenciesKind=""/>
      <Unknown index="101" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="102" dependencies="" dependenciesKind=""/>
      <Unknown index="103" dependencies="" dependenciesKind=""/>
      <Unknown index="104" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="105" dependencies="" dependenciesKind=""/>
      <Unknown index="106" dependencies="" dependenciesKind=""/>
      <Unknown index="107" dependencies="" dependenciesKind=""/>
      <Unknown index="108" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="109" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="110" dependencies="" dependenciesKind=""/>
      <Unknown index="111" dependencies="" dependenciesKind=""/>
      <Unknown index="112" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="113" dependencies="" dependenciesKind=""/>
      <Unknown index="114" dependencies="" dependenciesKind=""/>
      <Unknown index="115" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="116" dependencies="" dependenciesKind=""/>
      <Unknown index="117" dependencies="" dependenciesKind=""/>
      <Unknown index="118" dependencies="" dependenciesKind=""/>
      <Unknown index="119" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="120" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="121" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="122" dependencies="" dependenciesKind=""/>
      <Unknown index="123" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="124" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="125" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="126" dependencies="" dependenciesKind=""/>
      <Unknown index="127" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="128" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="129" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="130" dependencies="" dependenciesKind=""/>
      <Unknown index="131" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="132" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="133" dependencies="" dependenciesKind=""/>
      <Unknown index="134" dependencies="" dependenciesKind=""/>
      <Unknown index="135" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="136" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="137" dependencies="" dependenciesKind=""/>
      <Unknown index="138" dependencies="" dependenciesKind=""/>
      <Unknown index="139" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="140" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="141" dependencies="" dependenciesKind=""/>
      <Unknown index="142" dependencies="" dependenciesKind=""/>
      <Unknown index="143" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="144" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="145" dependencies="" dependenciesKind=""/>
      <Unknown index="146" dependencies="" dependenciesKind=""/>
      <Unknown index="147" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="148" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="149" dependencies="" dependenciesKind=""/>
      <Unknown index="150" dependencies="" dependenciesKind=""/>
      <Unknown index="151" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="152" dependencies="" dependenciesKind=""/>
      <Unknown index="153" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="154" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="155" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="156" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="157" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="158" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="159" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="160" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="161" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="162" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="163" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="164" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="165" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="166" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="167" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="168" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="169" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="170" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="171" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="172" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="173" dependencies="" dependenciesKind=""/>
      <Unknown index="174" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="175" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="176" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="177" dependencies="" dependenciesKind=""/>
      <Unknown index="178" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="179" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="180" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="181" dependencies="" dependenciesKind=""/>
      <Unknown index="182" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="183" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="184" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="185" dependencies="" dependenciesKind=""/>
      <Unknown index="186" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="187" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="188" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="189" dependencies="" dependenciesKind=""/>
      <Unknown index="190" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="191" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="192" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="193" dependencies="" dependenciesKind=""/>
      <Unknown index="194" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="195" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="196" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="197" dependencies="" dependenciesKind=""/>
      <Unknown index="198" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="199" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="200" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="201" dependencies="" dependenciesKind=""/>
      <Unknown index="202" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="203" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="204" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="205" dependencies="" dependenciesKind=""/>
      <Unknown index="206" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="207" dependencies="" dependenciesKind=""/>
      <Unknown index="208" dependencies="" dependenciesKind=""/>
      <Unknown index="209" dependencies="" dependenciesKind=""/>
      <Unknown index="210" dependencies="" dependenciesKind=""/>
      <Unknown index="211" dependencies="" dependenciesKind=""/>
      <Unknown index="212" dependencies="" dependenciesKind=""/>
      <Unknown index="213" dependencies="" dependenciesKind=""/>
      <Unknown index="214" dependencies="" dependenciesKind=""/>
      <Unknown index="215" dependencies="" dependenciesKind=""/>
      <Unknown index="216" dependencies="" dependenciesKind=""/>
      <Unknown index="217" dependencies="" dependenciesKind=""/>
      <Unknown index="218" dependencies="" dependenciesKind=""/>
      <Unknown index="219" dependencies="" dependenciesKind=""/>
      <Unknown index="220" dependencies="" dependenciesKind=""/>
      <Unknown index="221" dependencies="" dependenciesKind=""/>
      <Unknown index="222" dependencies="" dependenciesKind=""/>
      <Unknown index="223" dependencies="" dependenciesKind=""/>
      <Unknown index="224" dependencies="" dependenciesKind=""/>
      <Unknown index="225" dependencies="" dependenciesKind=""/>
      <Unknown index="226" dependencies="" dependenciesKind=""/>
      <Unknown index="227" dependencies="" dependenciesKind=""/>
      <Unknown index="228" dependencies="" dependenciesKind=""/>
      <Unknown index="229" dependencies="" dependenciesKind=""/>
      <Unknown index="230" dependencies="" dependenciesKind=""/>
      <Unknown index="231" dependencies="" dependenciesKind=""/>
      <Unknown index="232" dependencies="" dependenciesKind=""/>
      <Unknown index="233" dependencies="" dependenciesKind=""/>
      <Unknown index="234" dependencies="" dependenciesKind=""/>
      <Unknown index="235" dependencies="" dependenciesKind=""/>
      <Unknown index="236" dependencies="" dependenciesKind=""/>
      <Unknown index="237" dependencies="" dependenciesKind=""/>
      <Unknown index="238" dependencies="" dependenciesKind=""/>
      <Unknown index="239" dependencies="" dependenciesKind=""/>
      <Unknown index="240" dependencies="" dependenciesKind=""/>
      <Unknown index="241" dependencies="" dependenciesKind=""/>
      <Unknown index="242" dependencies="" dependenciesKind=""/>
      <Unknown index="243" dependencies="" dependenciesKind=""/>
      <Unknown index="244" dependencies="" dependenciesKind=""/>
      <Unknown index="245" dependencies="" dependenciesKind=""/>
      <Unknown index="246" dependencies="" dependenciesKind=""/>
      <Unknown index="247" dependencies="" dependenciesKind=""/>
      <Unknown index="248" dependencies="" dependenciesKind=""/>
      <Unknown index="249" dependencies="" dependenciesKind=""/>
      <Unknown index="250" dependencies="" dependenciesKind=""/>
      <Unknown index="251" dependencies="" dependenciesKind=""/>
      <Unknown index="252" dependencies="" dependenciesKind=""/>
      <Unknown index="253" dependencies="" dependenciesKind=""/>
      <Unknown index="254" dependencies="" dependenciesKind=""/>
      <Unknown index="255" dependencies="" dependenciesKind=""/>
      <Unknown index="256" dependencies="" dependenciesKind=""/>
      <Unknown index="257" dependencies="" dependenciesKind=""/>
      <Unknown index="258" dependencies="" dependenciesKind=""/>
      <Unknown index="259" dependencies="" dependenciesKind=""/>
      <Unknown index="260" dependencies="" dependenciesKind=""/>
      <Unknown index="261" dependencies="" dependenciesKind=""/>
      <Unknown index="262" dependencies="" dependenciesKind=""/>
      <Unknown index="263" dependencies="" dependenciesKind=""/>
      <Unknown index="264" dependencies="" dependenciesKind=""/>
      <Unknown index="265" dependencies="" dependenciesKind=""/>
      <Unknown index="266" dependencies="" dependenciesKind=""/>
      <Unknown index="267" dependencies="" dependenciesKind=""/>
      <Unknown index="268" dependencies="" dependenciesKind=""/>
      <Unknown index="269" dependencies="" dependenciesKind=""/>
      <Unknown index="270" dependencies="" dependenciesKind=""/>
      <Unknown index="271" dependencies="" dependenciesKind=""/>
      <Unknown index="272" dependencies="" dependenciesKind=""/>
      <Unknown index="273" dependencies="" dependenciesKind=""/>
      <Unknown index="274" dependencies="" dependenciesKind=""/>
      <Unknown index="275" dependencies="" dependenciesKind=""/>
      <Unknown index="276" dependencies="" dependenciesKind=""/>
      <Unknown index="277" dependencies="" dependenciesKind=""/>
      <Unknown index="278" dependencies="" dependenciesKind=""/>
      <Unknown index="279" dependencies="" dependenciesKind=""/>
      <Unknown index="280" dependencies="" dependenciesKind=""/>
      <Unknown index="281" dependencies="" dependenciesKind=""/>
      <Unknown index="282" dependencies="" dependenciesKind=""/>
      <Unknown index="283" dependencies="" dependenciesKind=""/>
      <Unknown index="284" dependencies="" dependenciesKind=""/>
      <Unknown index="285" dependencies="" dependenciesKind=""/>
      <Unknown index="286" dependencies="" dependenciesKind=""/>
      <Unknown index="287" dependencies="" dependenciesKind=""/>
      <Unknown index="288" dependencies="" dependenciesKind=""/>
      <Unknown index="289" dependencies="" dependenciesKind=""/>
      <Unknown index="290" dependencies="" dependenciesKind=""/>
      <Unknown index="291" dependencies="" dependenciesKind=""/>
      <Unknown index="292" dependencies="" dependenciesKind=""/>
      <Unknown index="293" dependencies="" dependenciesKind=""/>
      <Unknown index="294" dependencies="" dependenciesKind=""/>
      <Unknown index="295" dependencies="" dependenciesKind=""/>
      <Unknown index="296" dependencies="" dependenciesKind=""/>
      <Unknown index="297" dependencies="" dependenciesKind=""/>
      <Unknown index="298" dependencies="" dependenciesKind=""/>
      <Unknown index="299" dependencies="" dependenciesKind=""/>
      <Unknown index="300" dependencies="" dependenciesKind=""/>
      <Unknown index="301" dependencies="" dependenciesKind=""/>
      <Unknown index="302" dependencies="" dependenciesKind=""/>
      <Unknown index="303" dependencies="" dependenciesKind=""/>
      <Unknown index="304" dependencies="" dependenciesKind=""/>
      <Unknown index="305" dependencies="" dependenciesKind=""/>
      <Unknown index="306" dependencies="" dependenciesKind=""/>
      <Unknown index="307" dependencies="" dependenciesKind=""/>
      <Unknown index="308" dependencies="" dependenciesKind=""/>
      <Unknown index="309" dependencies="" dependenciesKind=""/>
      <Unknown index="310" dependencies="" dependenciesKind=""/>
      <Unknown index="311" dependencies="" dependenciesKind=""/>
      <Unknown index="312" dependencies="" dependenciesKind=""/>
      <Unknown index="313" dependencies="" dependenciesKind=""/>
      <Unknown index="314" dependencies="" dependenciesKind=""/>
      <Unknown index="315" dependencies="" dependenciesKind=""/>
      <Unknown index="316" dependencies="" dependenciesKind=""/>
      <Unknown index="317" dependencies="" dependenciesKind=""/>
      <Unknown index="318" dependencies="" dependenciesKind=""/>
      <Unknown index="319" dependencies="" dependenciesKind=""/>
      <Unknown index="320" dependencies="" dependenciesKind=""/>
      <Unknown index="321" dependencies="" dependenciesKind=""/>
      <Unknown index="322" dependencies="" dependenciesKind=""/>
      <Unknown index="323" dependencies="" dependenciesKind=""/>
      <Unknown index="324" dependencies="" dependenciesKind=""/>
      <Unknown index="325" dependencies="" dependenciesKind=""/>
      <Unknown index="326" dependencies="" dependenciesKind=""/>
      <Unknown index="327" dependencies="" dependenciesKind=""/>
      <Unknown index="328" dependencies="" dependenciesKind=""/>
      <Unknown index="329" dependencies="" dependenciesKind=""/>
      <Unknown index="330" dependencies="" dependenciesKind=""/>
      <Unknown index="331" dependencies="" dependenciesKind=""/>
      <Unknown index="332" dependencies="" dependenciesKind=""/>
      <Unknown index="333" dependencies="" dependenciesKind=""/>
      <Unknown index="334" dependencies="" dependenciesKind=""/>
      <Unknown index="335" dependencies="" dependenciesKind=""/>
      <Unknown index="336" dependencies="" dependenciesKind=""/>
      <Unknown index="337" dependencies="" dependenciesKind=""/>
      <Unknown index="338" dependencies="" dependenciesKind=""/>
      <Unknown index="339" dependencies="" dependenciesKind=""/>
      <Unknown index="340" dependencies="" dependenciesKind=""/>
      <Unknown index="341" dependencies="" dependenciesKind=""/>
      <Unknown index="342" dependencies="" dependenciesKind=""/>
      <Unknown index="343" dependencies="" dependenciesKind=""/>
      <Unknown index="344" dependencies="" dependenciesKind=""/>
      <Unknown index="345" dependencies="" dependenciesKind=""/>
      <Unknown index="346" dependencies="" dependenciesKind=""/>
      <Unknown index="347" dependencies="" dependenciesKind=""/>
      <Unknown index="348" dependencies="" dependenciesKind=""/>
      <Unknown index="349" dependencies="" dependenciesKind=""/>
      <Unknown index="350" dependencies="" dependenciesKind=""/>
      <Unknown index="351" dependencies="" dependenciesKind=""/>
      <Unknown index="352" dependencies="" dependenciesKind=""/>
      <Unknown index="353" dependencies="" dependenciesKind=""/>
      <Unknown index="354" dependencies="" dependenciesKind=""/>
      <Unknown index="355" dependencies="" dependenciesKind=""/>
      <Unknown index="356" dependencies="" dependenciesKind=""/>
      <Unknown index="357" dependencies="" dependenciesKind=""/>
      <Unknown index="358" dependencies="" dependenciesKind=""/>
      <Unknown index="359" dependencies="" dependenciesKind=""/>
      <Unknown index="360" dependencies="" dependenciesKind=""/>
      <Unknown index="361" dependencies="" dependenciesKind=""/>
      <Unknown index="362" dependencies="" dependenciesKind=""/>
      <Unknown index="363" dependencies="" dependenciesKind=""/>
      <Unknown index="364" dependencies="" dependenciesKind=""/>
      <Unknown index="365" dependencies="" dependenciesKind=""/>
      <Unknown index="366" dependencies="" dependenciesKind=""/>
      <Unknown index="367" dependencies="" dependenciesKind=""/>
      <Unknown index="368" dependencies="" dependenciesKind=""/>
      <Unknown index="369" dependencies="" dependenciesKind=""/>
      <Unknown index="370" dependencies="" dependenciesKind=""/>
      <Unknown index="371" dependencies="" dependenciesKind=""/>
      <Unknown index="372" dependencies="" dependenciesKind=""/>
      <Unknown index="373" dependencies="" dependenciesKind=""/>
      <Unknown index="374" dependencies="" dependenciesKind=""/>
      <Unknown index="375" dependencies="" dependenciesKind=""/>
      <Unknown index="376" dependencies="" dependenciesKind=""/>
      <Unknown index="377" dependencies="" dependenciesKind=""/>
      <Unknown index="378" dependencies="" dependenciesKind=""/>
      <Unknown index="379" dependencies="" dependenciesKind=""/>
      <Unknown index="380" dependencies="" dependenciesKind=""/>
      <Unknown index="381" dependencies="" dependenciesKind=""/>
      <Unknown index="382" dependencies="" dependenciesKind=""/>
      <Unknown index="383" dependencies="" dependenciesKind=""/>
      <Unknown index="384" dependencies="" dependenciesKind=""/>
      <Unknown index="385" dependencies="" dependenciesKind=""/>
      <Unknown index="386" dependencies="" dependenciesKind=""/>
      <Unknown index="387" dependencies="" dependenciesKind=""/>
      <Unknown index="388" dependencies="" dependenciesKind=""/>
      <Unknown index="389" dependencies="" dependenciesKind=""/>
      <Unknown index="390" dependencies="" dependenciesKind=""/>
      <Unknown index="391" dependencies="" dependenciesKind=""/>
      <Unknown index="392" dependencies="" dependenciesKind=""/>
      <Unknown index="393" dependencies="" dependenciesKind=""/>
      <Unknown index="394" dependencies="" dependenciesKind=""/>
      <Unknown index="395" dependencies="" dependenciesKind=""/>
      <Unknown index="396" dependencies="" dependenciesKind=""/>
      <Unknown index="397" dependencies="" dependenciesKind=""/>
      <Unknown index="398" dependencies="" dependenciesKind=""/>
      <Unknown index="399" dependencies="" dependenciesKind=""/>
      <Unknown index="400" dependencies="" dependenciesKind=""/>
      <Unknown index="401" dependencies="" dependenciesKind=""/>
      <Unknown index="402" dependencies="" dependenciesKind=""/>
      <Unknown index="403" dependencies="" dependenciesKind=""/>
      <Unknown index="404" dependencies="" dependenciesKind=""/>
      <Unknown index="405" dependencies="" dependenciesKind=""/>
      <Unknown index="406" dependencies="" dependenciesKind=""/>
      <Unknown index="407" dependencies="" dependenciesKind=""/>
      <Unknown index="408" dependencies="" dependenciesKind=""/>
      <Unknown index="409" dependencies="" dependenciesKind=""/>
      <Unknown index="410" dependencies="" dependenciesKind=""/>
      <Unknown index="411" dependencies="" dependenciesKind=""/>
      <Unknown index="412" dependencies="" dependenciesKind=""/>
      <Unknown index="413" dependencies="" dependenciesKind=""/>
      <Unknown index="414" dependencies="" dependenciesKind=""/>
      <Unknown index="415" dependencies="" dependenciesKind=""/>
      <Unknown index="416" dependencies="" dependenciesKind=""/>
      <Unknown index="417" dependencies="" dependenciesKind=""/>
      <Unknown index="418" dependencies="" dependenciesKind=""/>
      <Unknown index="419" dependencies="" dependenciesKind=""/>
      <Unknown index="420" dependencies="" dependenciesKind=""/>
      <Unknown index="421" dependencies="" dependenciesKind=""/>
      <Unknown index="422" dependencies="" dependenciesKind=""/>
      <Unknown index="423" dependencies="" dependenciesKind=""/>
      <Unknown index="424" dependencies="" dependenciesKind=""/>
      <Unknown index="425" dependencies="" dependenciesKind=""/>
      <Unknown index="426" dependencies="" dependenciesKind=""/>
      <Unknown index="427" dependencies="" dependenciesKind=""/>
      <Unknown index="428" dependencies="" dependenciesKind=""/>
      <Unknown index="429" dependencies="" dependenciesKind=""/>
      <Unknown index="430" dependencies="" dependenciesKind=""/>
      <Unknown index="431" dependencies="" dependenciesKind=""/>
      <Unknown index="432" dependencies="" dependenciesKind=""/>
      <Unknown index="433" dependencies="" dependenciesKind=""/>
      <Unknown index="434" dependencies="" dependenciesKind=""/>
      <Unknown index="435" dependencies="" dependenciesKind=""/>
      <Unknown index="436" dependencies="" dependenciesKind=""/>
      <Unknown index="437" dependencies="" dependenciesKind=""/>
      <Unknown index="438" dependencies="" dependenciesKind=""/>
      <Unknown index="439" dependencies="" dependenciesKind=""/>
      <Unknown index="440" dependencies="" dependenciesKind=""/>
      <Unknown index="441" dependencies="" dependenciesKind=""/>
      <Unknown index="442" dependencies="" dependenciesKind=""/>
      <Unknown index="443" dependencies="" dependenciesKind=""/>
      <Unknown index="444" dependencies="" dependenciesKind=""/>
      <Unknown index="445" dependencies="" dependenciesKind=""/>
      <Unknown index="446" dependencies="" dependenciesKind=""/>
      <Unknown index="447" dependencies="" dependenciesKind=""/>
      <Unknown index="448" dependencies="" dependenciesKind=""/>
      <Unknown index="449" dependencies="" dependenciesKind=""/>
      <Unknown index="450" dependencies="" dependenciesKind=""/>
      <Unknown index="451" dependencies="" dependenciesKind=""/>
      <Unknown index="452" dependencies="" dependenciesKind=""/>
      <Unknown index="453" dependencies="" dependenciesKind=""/>
      <Unknown index="454" dependencies="" dependenciesKind=""/>
      <Unknown index="455" dependencies="" dependenciesKind=""/>
      <Unknown index="456" dependencies="" dependenciesKind=""/>
      <Unknown index="457" dependencies="" dependenciesKind=""/>
      <Unknown index="458" dependencies="" dependenciesKind=""/>
      <Unknown index="459" dependencies="" dependenciesKind=""/>
      <Unknown index="460" dependencies="" dependenciesKind=""/>
      <Unknown index="461" dependencies="" dependenciesKind=""/>
      <Unknown index="462" dependencies="" dependenciesKind=""/>
      <Unknown index="463" dependencies="" dependenciesKind=""/>
      <Unknown index="464" dependencies="" dependenciesKind=""/>
      <Unknown index="465" dependencies="" dependenciesKind=""/>
      <Unknown index="466" dependencies="" dependenciesKind=""/>
      <Unknown index="467" dependencies="" dependenciesKind=""/>
      <Unknown index="468" dependencies="" dependenciesKind=""/>
      <Unknown index="469" dependencies="" dependenciesKind=""/>
      <Unknown index="470" dependencies="" dependenciesKind=""/>
      <Unknown index="471" dependencies="" dependenciesKind=""/>
      <Unknown index="472" dependencies="" dependenciesKind=""/>
      <Unknown index="473" dependencies="" dependenciesKind=""/>
      <Unknown index="474" dependencies="" dependenciesKind=""/>
      <Unknown index="475" dependencies="" dependenciesKind=""/>
      <Unknown index="476" dependencies="" dependenciesKind=""/>
      <Unknown index="477" dependencies="" dependenciesKind=""/>
      <Unknown index="478" dependencies="" dependenciesKind=""/>
      <Unknown index="479" dependencies="" dependenciesKind=""/>
      <Unknown index="480" dependencies="" dependenciesKind=""/>
      <Unknown index="481" dependencies="" dependenciesKind=""/>
      <Unknown index="482" dependencies="" dependenciesKind=""/>
      <Unknown index="483" dependencies="" dependenciesKind=""/>
      <Unknown index="484" dependencies="" dependenciesKind=""/>
      <Unknown index="485" dependencies="" dependenciesKind=""/>
      <Unknown index="486" dependencies="" dependenciesKind=""/>
      <Unknown index="487" dependencies="" dependenciesKind=""/>
      <Unknown index="488" dependencies="" dependenciesKind=""/>
      <Unknown index="489" dependencies="" dependenciesKind=""/>
      <Unknown index="490" dependencies="" dependenciesKind=""/>
      <Unknown index="491" dependencies="" dependenciesKind=""/>
      <Unknown index="492" dependencies="" dependenciesKind=""/>
      <Unknown index="493" dependencies="" dependenciesKind=""/>
      <Unknown index="494" dependencies="" dependenciesKind=""/>
      <Unknown index="495" dependencies="" dependenciesKind=""/>
      <Unknown index="496" dependencies="" dependenciesKind=""/>
      <Unknown index="497" dependencies="" dependenciesKind=""/>
      <Unknown index="498" dependencies="" dependenciesKind=""/>
      <Unknown index="499" dependencies="" dependenciesKind=""/>
      <Unknown index="500" dependencies="" dependenciesKind=""/>
      <Unknown index="501" dependencies="" dependenciesKind=""/>
      <Unknown index="502" dependencies="" dependenciesKind=""/>
      <Unknown index="503" dependencies="" dependenciesKind=""/>
      <Unknown index="504" dependencies="" dependenciesKind=""/>
      <Unknown index="505" dependencies="" dependenciesKind=""/>
      <Unknown index="506" dependencies="" dependenciesKind=""/>
      <Unknown index="507" dependencies="" dependenciesKind=""/>
      <Unknown index="508" dependencies="" dependenciesKind=""/>
      <Unknown index="509" dependencies="" dependenciesKind=""/>
      <Unknown index="510" dependencies="" dependenciesKind=""/>
      <Unknown index="511" dependencies="" dependenciesKind=""/>
      <Unknown index="512" dependencies="" dependenciesKind=""/>
      <Unknown index="513" dependencies="" dependenciesKind=""/>
      <Unknown index="514" dependencies="" dependenciesKind=""/>
      <Unknown index="515" dependencies="" dependenciesKind=""/>
      <Unknown index="516" dependencies="" dependenciesKind=""/>
      <Unknown index="517" dependencies="" dependenciesKind=""/>
      <Unknown index="518" dependencies="" dependenciesKind=""/>
      <Unknown index="519" dependencies="" dependenciesKind=""/>
      <Unknown index="520" dependencies="" dependenciesKind=""/>
      <Unknown index="521" dependencies="" dependenciesKind=""/>
      <Unknown index="522" dependencies="" dependenciesKind=""/>
      <Unknown index="523" dependencies="" dependenciesKind=""/>
      <Unknown index="524" dependencies="" dependenciesKind=""/>
      <Unknown index="525" dependencies="" dependenciesKind=""/>
      <Unknown index="526" dependencies="" dependenciesKind=""/>
      <Unknown index="527" dependencies="" dependenciesKind=""/>
      <Unknown index="528" dependencies="" dependenciesKind=""/>
      <Unknown index="529" dependencies="" dependenciesKind=""/>
      <Unknown index="530" dependencies="" dependenciesKind=""/>
      <Unknown index="531" dependencies="" dependenciesKind=""/>
      <Unknown index="532" dependencies="" dependenciesKind=""/>
      <Unknown index="533" dependencies="" dependenciesKind=""/>
      <Unknown index="534" dependencies="" dependenciesKind=""/>
      <Unknown index="535" dependencies="" dependenciesKind=""/>
      <Unknown index="536" dependencies="" dependenciesKind=""/>
      <Unknown index="537" dependencies="" dependenciesKind=""/>
      <Unknown index="538" dependencies="" dependenciesKind=""/>
      <Unknown index="539" dependencies="" dependenciesKind=""/>
      <Unknown index="540" dependencies="" dependenciesKind=""/>
      <Unknown index="541" dependencies="" dependenciesKind=""/>
      <Unknown index="542" dependencies="" dependenciesKind=""/>
      <Unknown index="543" dependencies="" dependenciesKind=""/>
      <Unknown index="544" dependencies="" dependenciesKind=""/>
      <Unknown index="545" dependencies="" dependenciesKind=""/>
      <Unknown index="546" dependencies="" dependenciesKind=""/>
      <Unknown index="547" dependencies="" dependenciesKind=""/>
      <Unknown index="556" dependencies="" dependenciesKind=""/>
      <Unknown index="557" dependencies="" dependenciesKind=""/>
      <Unknown index="586" dependencies="" dependenciesKind=""/>
      <Unknown index="587" dependencies="" dependenciesKind=""/>
      <Unknown index="596" dependencies="" dependenciesKind=""/>
      <Unknown index="597" dependencies="" dependenciesKind=""/>
      <Unknown index="646" dependencies="" dependenciesKind=""/>
      <Unknown index="647" dependencies="" dependenciesKind=""/>
      <Unknown index="656" dependencies="" dependenciesKind=""/>
      <Unknown index="657" dependencies="" dependenciesKind=""/>
      <Unknown index="666" dependencies="" dependenciesKind=""/>
      <Unknown index="667" dependencies="" dependenciesKind=""/>
      <Unknown index="676" dependencies="" dependenciesKind=""/>
      <Unknown index="677" dependencies="" dependenciesKind=""/>
      <Unknown index="751" dependencies="" dependenciesKind=""/>
      <Unknown index="767" dependencies="" dependenciesKind=""/>
      <Unknown index="783" dependencies="" dependenciesKind=""/>
      <Unknown index="784" dependencies="" dependenciesKind=""/>
      <Unknown index="799" dependencies="" dependenciesKind=""/>
      <Unknown index="800" dependencies="" dependenciesKind=""/>
      <Unknown index="815" dependencies="" dependenciesKind=""/>
      <Unknown index="816" dependencies="" dependenciesKind=""/>
      <Unknown index="831" dependencies="" dependenciesKind=""/>
      <Unknown index="832" dependencies="" dependenciesKind=""/>
      <Unknown index="847" dependencies="" dependenciesKind=""/>
      <Unknown index="848" dependencies="" dependenciesKind=""/>
      <Unknown index="863" dependencies="" dependenciesKind=""/>
      <Unknown index="864" dependencies="" dependenciesKind=""/>
      <Unknown index="879" dependencies="" dependenciesKind=""/>
      <Unknown index="880" dependencies="" dependenciesKind=""/>
      <Unknown index="895" dependencies="" dependenciesKind=""/>
      <Unknown index="896" dependencies="" dependenciesKind=""/>
      <Unknown index="917" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="918" dependencies="5" dependenciesKind="dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
