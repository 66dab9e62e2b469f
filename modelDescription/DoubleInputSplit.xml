<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="DoubleInputSplit" guid="{cc55c8bb-b404-123c-a7d5-54fc39a35fad}" description="Double-input split-torque transmission ([Double-input split n.d.] Table 1): two speed-driven engines, torque-driven rotor" generationTool="geartrain 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="DoubleInputSplit" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="lifecycle and step events"/>
    <Category name="logStatusWarning" description="calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="steps refused before they ran (fmi2Discard), with the reason"/>
    <Category name="logStatusError" description="calls that returned fmi2Error, with the reason"/>
    <Category name="logStatusFatal" description="calls that returned fmi2Fatal"/>
    <Category name="logAll" description="everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.05" tolerance="1e-4" stepSize="1e-4"/>
  <ModelVariables>
    <ScalarVariable name="right_input.speed" valueReference="0" description="prescribed speed at port right_input" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5" start="1047.1975511965977"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.torque" valueReference="1" description="torque the port shaft applies to the train at right_input, positive in the forward sense of its member, the way it turns when the reference speed is positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.angle" valueReference="2" description="angle of port node right_input" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.speed" valueReference="3" description="prescribed speed at port left_input" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5" start="1047.1975511965977"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.torque" valueReference="4" description="torque the port shaft applies to the train at left_input, positive in the forward sense of its member, the way it turns when the reference speed is positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.angle" valueReference="5" description="angle of port node left_input" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.torque" valueReference="6" description="torque applied at port rotor, positive in the forward sense of its member, the way it turns when the reference speed is positive (a load is negative)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1e10" max="1e10" start="-28224.6"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.speed" valueReference="7" description="speed of port node rotor" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.angle" valueReference="8" description="angle of port node rotor" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.dte" valueReference="9" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.force" valueReference="10" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.stiffness" valueReference="11" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.ste" valueReference="12" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.dte_rms" valueReference="13" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.dte_pp" valueReference="14" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.contact" valueReference="15" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.force_max" valueReference="16" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.dte" valueReference="17" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.force" valueReference="18" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.stiffness" valueReference="19" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.ste" valueReference="20" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.dte_rms" valueReference="21" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.dte_pp" valueReference="22" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.contact" valueReference="23" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.force_max" valueReference="24" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.dte" valueReference="25" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.force" valueReference="26" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.stiffness" valueReference="27" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.ste" valueReference="28" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.dte_rms" valueReference="29" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.dte_pp" valueReference="30" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.contact" valueReference="31" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.force_max" valueReference="32" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.dte" valueReference="33" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.force" valueReference="34" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.stiffness" valueReference="35" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.ste" valueReference="36" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.dte_rms" valueReference="37" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.dte_pp" valueReference="38" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.contact" valueReference="39" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.force_max" valueReference="40" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.dte" valueReference="41" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.force" valueReference="42" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.stiffness" valueReference="43" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.ste" valueReference="44" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.dte_rms" valueReference="45" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.dte_pp" valueReference="46" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.contact" valueReference="47" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.force_max" valueReference="48" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.dte" valueReference="49" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.force" valueReference="50" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.stiffness" valueReference="51" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.ste" valueReference="52" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.dte_rms" valueReference="53" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.dte_pp" valueReference="54" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.contact" valueReference="55" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.force_max" valueReference="56" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.dte" valueReference="57" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.force" valueReference="58" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.stiffness" valueReference="59" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.ste" valueReference="60" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.dte_rms" valueReference="61" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.dte_pp" valueReference="62" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.contact" valueReference="63" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.force_max" valueReference="64" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.dte" valueReference="65" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.force" valueReference="66" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.stiffness" valueReference="67" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.ste" valueReference="68" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.dte_rms" valueReference="69" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.dte_pp" valueReference="70" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.contact" valueReference="71" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.force_max" valueReference="72" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion_support.fx" valueReference="73" description="force bearing right_pinion_support transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion_support.fy" valueReference="74" description="force bearing right_pinion_support transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion_support.fz" valueReference="75" description="force bearing right_pinion_support transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_support.fx" valueReference="76" description="force bearing right_1_support transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_support.fy" valueReference="77" description="force bearing right_1_support transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_support.fz" valueReference="78" description="force bearing right_1_support transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_support.fx" valueReference="79" description="force bearing right_2_support transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_support.fy" valueReference="80" description="force bearing right_2_support transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_support.fz" valueReference="81" description="force bearing right_2_support transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion_support.fx" valueReference="82" description="force bearing left_pinion_support transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion_support.fy" valueReference="83" description="force bearing left_pinion_support transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion_support.fz" valueReference="84" description="force bearing left_pinion_support transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_support.fx" valueReference="85" description="force bearing left_1_support transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_support.fy" valueReference="86" description="force bearing left_1_support transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_support.fz" valueReference="87" description="force bearing left_1_support transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_support.fx" valueReference="88" description="force bearing left_2_support transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_support.fy" valueReference="89" description="force bearing left_2_support transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_support.fz" valueReference="90" description="force bearing left_2_support transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="output_support.fx" valueReference="91" description="force bearing output_support transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="output_support.fy" valueReference="92" description="force bearing output_support transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="output_support.fz" valueReference="93" description="force bearing output_support transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.x" valueReference="94" description="translation of the body of gear right_pinion along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.y" valueReference="95" description="translation of the body of gear right_pinion along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.z" valueReference="96" description="translation of the body of gear right_pinion along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.speed" valueReference="97" description="speed of gear right_pinion" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.x" valueReference="98" description="translation of the body of gear right_1_spur along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.y" valueReference="99" description="translation of the body of gear right_1_spur along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.z" valueReference="100" description="translation of the body of gear right_1_spur along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.speed" valueReference="101" description="speed of gear right_1_spur" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.x" valueReference="102" description="translation of the body of gear right_1_helix along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.y" valueReference="103" description="translation of the body of gear right_1_helix along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.z" valueReference="104" description="translation of the body of gear right_1_helix along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.speed" valueReference="105" description="speed of gear right_1_helix" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.x" valueReference="106" description="translation of the body of gear right_2_spur along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.y" valueReference="107" description="translation of the body of gear right_2_spur along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.z" valueReference="108" description="translation of the body of gear right_2_spur along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.speed" valueReference="109" description="speed of gear right_2_spur" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.x" valueReference="110" description="translation of the body of gear right_2_helix along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.y" valueReference="111" description="translation of the body of gear right_2_helix along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.z" valueReference="112" description="translation of the body of gear right_2_helix along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.speed" valueReference="113" description="speed of gear right_2_helix" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.x" valueReference="114" description="translation of the body of gear left_pinion along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.y" valueReference="115" description="translation of the body of gear left_pinion along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.z" valueReference="116" description="translation of the body of gear left_pinion along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.speed" valueReference="117" description="speed of gear left_pinion" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.x" valueReference="118" description="translation of the body of gear left_1_spur along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.y" valueReference="119" description="translation of the body of gear left_1_spur along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.z" valueReference="120" description="translation of the body of gear left_1_spur along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.speed" valueReference="121" description="speed of gear left_1_spur" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.x" valueReference="122" description="translation of the body of gear left_1_helix along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.y" valueReference="123" description="translation of the body of gear left_1_helix along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.z" valueReference="124" description="translation of the body of gear left_1_helix along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.speed" valueReference="125" description="speed of gear left_1_helix" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.x" valueReference="126" description="translation of the body of gear left_2_spur along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.y" valueReference="127" description="translation of the body of gear left_2_spur along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.z" valueReference="128" description="translation of the body of gear left_2_spur along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.speed" valueReference="129" description="speed of gear left_2_spur" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.x" valueReference="130" description="translation of the body of gear left_2_helix along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.y" valueReference="131" description="translation of the body of gear left_2_helix along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.z" valueReference="132" description="translation of the body of gear left_2_helix along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.speed" valueReference="133" description="speed of gear left_2_helix" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="output.x" valueReference="134" description="translation of the body of gear output along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="output.y" valueReference="135" description="translation of the body of gear output along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="output.z" valueReference="136" description="translation of the body of gear output along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="output.speed" valueReference="137" description="speed of gear output" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="right_split.load_sharing" valueReference="138" description="load sharing coefficient Omega: the largest N max(P_k) / sum max(P_k) over the tooth periods so far ([Double-input split n.d.] eq. 10-12)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split.load_sharing_period" valueReference="139" description="N max(P_k) / sum max(P_k) over the last complete tooth period ([Double-input split n.d.] eq. 10)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence.load_sharing" valueReference="140" description="load sharing coefficient Omega: the largest N max(P_k) / sum max(P_k) over the tooth periods so far ([Double-input split n.d.] eq. 10-12)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence.load_sharing_period" valueReference="141" description="N max(P_k) / sum max(P_k) over the last complete tooth period ([Double-input split n.d.] eq. 10)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split.load_sharing" valueReference="142" description="load sharing coefficient Omega: the largest N max(P_k) / sum max(P_k) over the tooth periods so far ([Double-input split n.d.] eq. 10-12)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split.load_sharing_period" valueReference="143" description="N max(P_k) / sum max(P_k) over the last complete tooth period ([Double-input split n.d.] eq. 10)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence.load_sharing" valueReference="144" description="load sharing coefficient Omega: the largest N max(P_k) / sum max(P_k) over the tooth periods so far ([Double-input split n.d.] eq. 10-12)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence.load_sharing_period" valueReference="145" description="N max(P_k) / sum max(P_k) over the last complete tooth period ([Double-input split n.d.] eq. 10)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].frequency" valueReference="146" description="natural frequency 1 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].torsional" valueReference="147" description="fraction of the kinetic energy of mode 1 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].lateral" valueReference="148" description="fraction of the kinetic energy of mode 1 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].axial" valueReference="149" description="fraction of the kinetic energy of mode 1 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].tilt" valueReference="150" description="fraction of the kinetic energy of mode 1 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].mesh_strain" valueReference="151" description="fraction of the strain energy of mode 1 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].bearing_strain" valueReference="152" description="fraction of the strain energy of mode 1 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].part" valueReference="153" description="part with the largest share of the kinetic energy of mode 1: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].frequency" valueReference="154" description="natural frequency 2 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].torsional" valueReference="155" description="fraction of the kinetic energy of mode 2 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].lateral" valueReference="156" description="fraction of the kinetic energy of mode 2 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].axial" valueReference="157" description="fraction of the kinetic energy of mode 2 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].tilt" valueReference="158" description="fraction of the kinetic energy of mode 2 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].mesh_strain" valueReference="159" description="fraction of the strain energy of mode 2 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].bearing_strain" valueReference="160" description="fraction of the strain energy of mode 2 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].part" valueReference="161" description="part with the largest share of the kinetic energy of mode 2: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].frequency" valueReference="162" description="natural frequency 3 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].torsional" valueReference="163" description="fraction of the kinetic energy of mode 3 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].lateral" valueReference="164" description="fraction of the kinetic energy of mode 3 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].axial" valueReference="165" description="fraction of the kinetic energy of mode 3 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].tilt" valueReference="166" description="fraction of the kinetic energy of mode 3 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].mesh_strain" valueReference="167" description="fraction of the strain energy of mode 3 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].bearing_strain" valueReference="168" description="fraction of the strain energy of mode 3 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].part" valueReference="169" description="part with the largest share of the kinetic energy of mode 3: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].frequency" valueReference="170" description="natural frequency 4 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].torsional" valueReference="171" description="fraction of the kinetic energy of mode 4 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].lateral" valueReference="172" description="fraction of the kinetic energy of mode 4 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].axial" valueReference="173" description="fraction of the kinetic energy of mode 4 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].tilt" valueReference="174" description="fraction of the kinetic energy of mode 4 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].mesh_strain" valueReference="175" description="fraction of the strain energy of mode 4 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].bearing_strain" valueReference="176" description="fraction of the strain energy of mode 4 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].part" valueReference="177" description="part with the largest share of the kinetic energy of mode 4: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].frequency" valueReference="178" description="natural frequency 5 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].torsional" valueReference="179" description="fraction of the kinetic energy of mode 5 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].lateral" valueReference="180" description="fraction of the kinetic energy of mode 5 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].axial" valueReference="181" description="fraction of the kinetic energy of mode 5 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].tilt" valueReference="182" description="fraction of the kinetic energy of mode 5 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].mesh_strain" valueReference="183" description="fraction of the strain energy of mode 5 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].bearing_strain" valueReference="184" description="fraction of the strain energy of mode 5 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].part" valueReference="185" description="part with the largest share of the kinetic energy of mode 5: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].frequency" valueReference="186" description="natural frequency 6 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].torsional" valueReference="187" description="fraction of the kinetic energy of mode 6 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].lateral" valueReference="188" description="fraction of the kinetic energy of mode 6 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].axial" valueReference="189" description="fraction of the kinetic energy of mode 6 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].tilt" valueReference="190" description="fraction of the kinetic energy of mode 6 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].mesh_strain" valueReference="191" description="fraction of the strain energy of mode 6 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].bearing_strain" valueReference="192" description="fraction of the strain energy of mode 6 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].part" valueReference="193" description="part with the largest share of the kinetic energy of mode 6: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].frequency" valueReference="194" description="natural frequency 7 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].torsional" valueReference="195" description="fraction of the kinetic energy of mode 7 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].lateral" valueReference="196" description="fraction of the kinetic energy of mode 7 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].axial" valueReference="197" description="fraction of the kinetic energy of mode 7 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].tilt" valueReference="198" description="fraction of the kinetic energy of mode 7 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].mesh_strain" valueReference="199" description="fraction of the strain energy of mode 7 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].bearing_strain" valueReference="200" description="fraction of the strain energy of mode 7 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].part" valueReference="201" description="part with the largest share of the kinetic energy of mode 7: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].frequency" valueReference="202" description="natural frequency 8 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].torsional" valueReference="203" description="fraction of the kinetic energy of mode 8 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].lateral" valueReference="204" description="fraction of the kinetic energy of mode 8 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].axial" valueReference="205" description="fraction of the kinetic energy of mode 8 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].tilt" valueReference="206" description="fraction of the kinetic energy of mode 8 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].mesh_strain" valueReference="207" description="fraction of the strain energy of mode 8 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].bearing_strain" valueReference="208" description="fraction of the strain energy of mode 8 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].part" valueReference="209" description="part with the largest share of the kinetic energy of mode 8: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].frequency" valueReference="210" description="natural frequency 9 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].torsional" valueReference="211" description="fraction of the kinetic energy of mode 9 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].lateral" valueReference="212" description="fraction of the kinetic energy of mode 9 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].axial" valueReference="213" description="fraction of the kinetic energy of mode 9 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].tilt" valueReference="214" description="fraction of the kinetic energy of mode 9 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].mesh_strain" valueReference="215" description="fraction of the strain energy of mode 9 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].bearing_strain" valueReference="216" description="fraction of the strain energy of mode 9 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].part" valueReference="217" description="part with the largest share of the kinetic energy of mode 9: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].frequency" valueReference="218" description="natural frequency 10 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].torsional" valueReference="219" description="fraction of the kinetic energy of mode 10 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].lateral" valueReference="220" description="fraction of the kinetic energy of mode 10 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].axial" valueReference="221" description="fraction of the kinetic energy of mode 10 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].tilt" valueReference="222" description="fraction of the kinetic energy of mode 10 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].mesh_strain" valueReference="223" description="fraction of the strain energy of mode 10 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].bearing_strain" valueReference="224" description="fraction of the strain energy of mode 10 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].part" valueReference="225" description="part with the largest share of the kinetic energy of mode 10: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].frequency" valueReference="226" description="natural frequency 11 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].torsional" valueReference="227" description="fraction of the kinetic energy of mode 11 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].lateral" valueReference="228" description="fraction of the kinetic energy of mode 11 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].axial" valueReference="229" description="fraction of the kinetic energy of mode 11 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].tilt" valueReference="230" description="fraction of the kinetic energy of mode 11 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].mesh_strain" valueReference="231" description="fraction of the strain energy of mode 11 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].bearing_strain" valueReference="232" description="fraction of the strain energy of mode 11 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].part" valueReference="233" description="part with the largest share of the kinetic energy of mode 11: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].frequency" valueReference="234" description="natural frequency 12 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].torsional" valueReference="235" description="fraction of the kinetic energy of mode 12 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].lateral" valueReference="236" description="fraction of the kinetic energy of mode 12 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].axial" valueReference="237" description="fraction of the kinetic energy of mode 12 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].tilt" valueReference="238" description="fraction of the kinetic energy of mode 12 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].mesh_strain" valueReference="239" description="fraction of the strain energy of mode 12 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].bearing_strain" valueReference="240" description="fraction of the strain energy of mode 12 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].part" valueReference="241" description="part with the largest share of the kinetic energy of mode 12: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].frequency" valueReference="242" description="natural frequency 13 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].torsional" valueReference="243" description="fraction of the kinetic energy of mode 13 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].lateral" valueReference="244" description="fraction of the kinetic energy of mode 13 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].axial" valueReference="245" description="fraction of the kinetic energy of mode 13 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].tilt" valueReference="246" description="fraction of the kinetic energy of mode 13 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].mesh_strain" valueReference="247" description="fraction of the strain energy of mode 13 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].bearing_strain" valueReference="248" description="fraction of the strain energy of mode 13 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].part" valueReference="249" description="part with the largest share of the kinetic energy of mode 13: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].frequency" valueReference="250" description="natural frequency 14 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].torsional" valueReference="251" description="fraction of the kinetic energy of mode 14 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].lateral" valueReference="252" description="fraction of the kinetic energy of mode 14 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].axial" valueReference="253" description="fraction of the kinetic energy of mode 14 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].tilt" valueReference="254" description="fraction of the kinetic energy of mode 14 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].mesh_strain" valueReference="255" description="fraction of the strain energy of mode 14 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].bearing_strain" valueReference="256" description="fraction of the strain energy of mode 14 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].part" valueReference="257" description="part with the largest share of the kinetic energy of mode 14: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].frequency" valueReference="258" description="natural frequency 15 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].torsional" valueReference="259" description="fraction of the kinetic energy of mode 15 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].lateral" valueReference="260" description="fraction of the kinetic energy of mode 15 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].axial" valueReference="261" description="fraction of the kinetic energy of mode 15 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].tilt" valueReference="262" description="fraction of the kinetic energy of mode 15 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].mesh_strain" valueReference="263" description="fraction of the strain energy of mode 15 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].bearing_strain" valueReference="264" description="fraction of the strain energy of mode 15 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].part" valueReference="265" description="part with the largest share of the kinetic energy of mode 15: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].frequency" valueReference="266" description="natural frequency 16 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].torsional" valueReference="267" description="fraction of the kinetic energy of mode 16 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].lateral" valueReference="268" description="fraction of the kinetic energy of mode 16 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].axial" valueReference="269" description="fraction of the kinetic energy of mode 16 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].tilt" valueReference="270" description="fraction of the kinetic energy of mode 16 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].mesh_strain" valueReference="271" description="fraction of the strain energy of mode 16 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].bearing_strain" valueReference="272" description="fraction of the strain energy of mode 16 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].part" valueReference="273" description="part with the largest share of the kinetic energy of mode 16: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].frequency" valueReference="274" description="natural frequency 17 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].torsional" valueReference="275" description="fraction of the kinetic energy of mode 17 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].lateral" valueReference="276" description="fraction of the kinetic energy of mode 17 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].axial" valueReference="277" description="fraction of the kinetic energy of mode 17 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].tilt" valueReference="278" description="fraction of the kinetic energy of mode 17 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].mesh_strain" valueReference="279" description="fraction of the strain energy of mode 17 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].bearing_strain" valueReference="280" description="fraction of the strain energy of mode 17 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].part" valueReference="281" description="part with the largest share of the kinetic energy of mode 17: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].frequency" valueReference="282" description="natural frequency 18 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].torsional" valueReference="283" description="fraction of the kinetic energy of mode 18 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].lateral" valueReference="284" description="fraction of the kinetic energy of mode 18 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].axial" valueReference="285" description="fraction of the kinetic energy of mode 18 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].tilt" valueReference="286" description="fraction of the kinetic energy of mode 18 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].mesh_strain" valueReference="287" description="fraction of the strain energy of mode 18 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].bearing_strain" valueReference="288" description="fraction of the strain energy of mode 18 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].part" valueReference="289" description="part with the largest share of the kinetic energy of mode 18: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].frequency" valueReference="290" description="natural frequency 19 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].torsional" valueReference="291" description="fraction of the kinetic energy of mode 19 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].lateral" valueReference="292" description="fraction of the kinetic energy of mode 19 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].axial" valueReference="293" description="fraction of the kinetic energy of mode 19 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].tilt" valueReference="294" description="fraction of the kinetic energy of mode 19 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].mesh_strain" valueReference="295" description="fraction of the strain energy of mode 19 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].bearing_strain" valueReference="296" description="fraction of the strain energy of mode 19 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].part" valueReference="297" description="part with the largest share of the kinetic energy of mode 19: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].frequency" valueReference="298" description="natural frequency 20 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].torsional" valueReference="299" description="fraction of the kinetic energy of mode 20 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].lateral" valueReference="300" description="fraction of the kinetic energy of mode 20 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].axial" valueReference="301" description="fraction of the kinetic energy of mode 20 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].tilt" valueReference="302" description="fraction of the kinetic energy of mode 20 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].mesh_strain" valueReference="303" description="fraction of the strain energy of mode 20 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].bearing_strain" valueReference="304" description="fraction of the strain energy of mode 20 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].part" valueReference="305" description="part with the largest share of the kinetic energy of mode 20: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].frequency" valueReference="306" description="natural frequency 21 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].torsional" valueReference="307" description="fraction of the kinetic energy of mode 21 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].lateral" valueReference="308" description="fraction of the kinetic energy of mode 21 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].axial" valueReference="309" description="fraction of the kinetic energy of mode 21 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].tilt" valueReference="310" description="fraction of the kinetic energy of mode 21 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].mesh_strain" valueReference="311" description="fraction of the strain energy of mode 21 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].bearing_strain" valueReference="312" description="fraction of the strain energy of mode 21 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].part" valueReference="313" description="part with the largest share of the kinetic energy of mode 21: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].frequency" valueReference="314" description="natural frequency 22 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].torsional" valueReference="315" description="fraction of the kinetic energy of mode 22 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].lateral" valueReference="316" description="fraction of the kinetic energy of mode 22 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].axial" valueReference="317" description="fraction of the kinetic energy of mode 22 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].tilt" valueReference="318" description="fraction of the kinetic energy of mode 22 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].mesh_strain" valueReference="319" description="fraction of the strain energy of mode 22 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].bearing_strain" valueReference="320" description="fraction of the strain energy of mode 22 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].part" valueReference="321" description="part with the largest share of the kinetic energy of mode 22: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].frequency" valueReference="322" description="natural frequency 23 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].torsional" valueReference="323" description="fraction of the kinetic energy of mode 23 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].lateral" valueReference="324" description="fraction of the kinetic energy of mode 23 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].axial" valueReference="325" description="fraction of the kinetic energy of mode 23 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].tilt" valueReference="326" description="fraction of the kinetic energy of mode 23 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].mesh_strain" valueReference="327" description="fraction of the strain energy of mode 23 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].bearing_strain" valueReference="328" description="fraction of the strain energy of mode 23 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].part" valueReference="329" description="part with the largest share of the kinetic energy of mode 23: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].frequency" valueReference="330" description="natural frequency 24 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].torsional" valueReference="331" description="fraction of the kinetic energy of mode 24 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].lateral" valueReference="332" description="fraction of the kinetic energy of mode 24 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].axial" valueReference="333" description="fraction of the kinetic energy of mode 24 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].tilt" valueReference="334" description="fraction of the kinetic energy of mode 24 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].mesh_strain" valueReference="335" description="fraction of the strain energy of mode 24 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].bearing_strain" valueReference="336" description="fraction of the strain energy of mode 24 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].part" valueReference="337" description="part with the largest share of the kinetic energy of mode 24: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].frequency" valueReference="338" description="natural frequency 25 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].torsional" valueReference="339" description="fraction of the kinetic energy of mode 25 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].lateral" valueReference="340" description="fraction of the kinetic energy of mode 25 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].axial" valueReference="341" description="fraction of the kinetic energy of mode 25 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].tilt" valueReference="342" description="fraction of the kinetic energy of mode 25 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].mesh_strain" valueReference="343" description="fraction of the strain energy of mode 25 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].bearing_strain" valueReference="344" description="fraction of the strain energy of mode 25 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].part" valueReference="345" description="part with the largest share of the kinetic energy of mode 25: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].frequency" valueReference="346" description="natural frequency 26 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].torsional" valueReference="347" description="fraction of the kinetic energy of mode 26 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].lateral" valueReference="348" description="fraction of the kinetic energy of mode 26 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].axial" valueReference="349" description="fraction of the kinetic energy of mode 26 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].tilt" valueReference="350" description="fraction of the kinetic energy of mode 26 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].mesh_strain" valueReference="351" description="fraction of the strain energy of mode 26 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].bearing_strain" valueReference="352" description="fraction of the strain energy of mode 26 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].part" valueReference="353" description="part with the largest share of the kinetic energy of mode 26: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.base_radius" valueReference="354" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.base_radius" valueReference="355" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.base_radius" valueReference="356" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.base_radius" valueReference="357" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.base_radius" valueReference="358" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.base_radius" valueReference="359" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.base_radius" valueReference="360" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.base_radius" valueReference="361" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.base_radius" valueReference="362" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.base_radius" valueReference="363" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="output.base_radius" valueReference="364" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.base_helix_angle" valueReference="365" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.contact_ratio" valueReference="366" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.transverse_contact_ratio" valueReference="367" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.overlap_ratio" valueReference="368" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.working_pressure_angle" valueReference="369" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.base_helix_angle" valueReference="370" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.contact_ratio" valueReference="371" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.transverse_contact_ratio" valueReference="372" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.overlap_ratio" valueReference="373" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.working_pressure_angle" valueReference="374" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.base_helix_angle" valueReference="375" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.contact_ratio" valueReference="376" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.transverse_contact_ratio" valueReference="377" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.overlap_ratio" valueReference="378" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.working_pressure_angle" valueReference="379" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.base_helix_angle" valueReference="380" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.contact_ratio" valueReference="381" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.transverse_contact_ratio" valueReference="382" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.overlap_ratio" valueReference="383" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.working_pressure_angle" valueReference="384" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.base_helix_angle" valueReference="385" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.contact_ratio" valueReference="386" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.transverse_contact_ratio" valueReference="387" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.overlap_ratio" valueReference="388" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.working_pressure_angle" valueReference="389" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.base_helix_angle" valueReference="390" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.contact_ratio" valueReference="391" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.transverse_contact_ratio" valueReference="392" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.overlap_ratio" valueReference="393" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.working_pressure_angle" valueReference="394" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.base_helix_angle" valueReference="395" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.contact_ratio" valueReference="396" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.transverse_contact_ratio" valueReference="397" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.overlap_ratio" valueReference="398" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.working_pressure_angle" valueReference="399" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.base_helix_angle" valueReference="400" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.contact_ratio" valueReference="401" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.transverse_contact_ratio" valueReference="402" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.overlap_ratio" valueReference="403" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.working_pressure_angle" valueReference="404" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.teeth" valueReference="405" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="31"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.normal_module" valueReference="406" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.normal_pressure_angle" valueReference="407" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.39269908169872414"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.helix_angle" valueReference="408" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.face_width" valueReference="409" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.048"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.profile_shift" valueReference="410" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.addendum_coefficient" valueReference="411" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.dedendum_coefficient" valueReference="412" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.mass" valueReference="413" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.inertia" valueReference="414" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.teeth" valueReference="415" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="98"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.normal_module" valueReference="416" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.normal_pressure_angle" valueReference="417" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.39269908169872414"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.helix_angle" valueReference="418" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.face_width" valueReference="419" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.048"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.profile_shift" valueReference="420" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.addendum_coefficient" valueReference="421" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.dedendum_coefficient" valueReference="422" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.mass" valueReference="423" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.inertia" valueReference="424" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.teeth" valueReference="425" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="23"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.normal_module" valueReference="426" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.00394"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.normal_pressure_angle" valueReference="427" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.helix_angle" valueReference="428" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.face_width" valueReference="429" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.profile_shift" valueReference="430" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.addendum_coefficient" valueReference="431" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.dedendum_coefficient" valueReference="432" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.mass" valueReference="433" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.inertia" valueReference="434" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.teeth" valueReference="435" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="98"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.normal_module" valueReference="436" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.normal_pressure_angle" valueReference="437" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.39269908169872414"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.helix_angle" valueReference="438" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.face_width" valueReference="439" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.048"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.profile_shift" valueReference="440" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.addendum_coefficient" valueReference="441" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.dedendum_coefficient" valueReference="442" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.mass" valueReference="443" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.inertia" valueReference="444" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.teeth" valueReference="445" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="23"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.normal_module" valueReference="446" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.00394"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.normal_pressure_angle" valueReference="447" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.helix_angle" valueReference="448" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.face_width" valueReference="449" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.profile_shift" valueReference="450" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.addendum_coefficient" valueReference="451" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.dedendum_coefficient" valueReference="452" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.mass" valueReference="453" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.inertia" valueReference="454" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.teeth" valueReference="455" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="31"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.normal_module" valueReference="456" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.normal_pressure_angle" valueReference="457" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.39269908169872414"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.helix_angle" valueReference="458" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.face_width" valueReference="459" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.048"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.profile_shift" valueReference="460" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.addendum_coefficient" valueReference="461" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.dedendum_coefficient" valueReference="462" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.mass" valueReference="463" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.inertia" valueReference="464" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.teeth" valueReference="465" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="98"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.normal_module" valueReference="466" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.normal_pressure_angle" valueReference="467" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.39269908169872414"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.helix_angle" valueReference="468" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.face_width" valueReference="469" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.048"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.profile_shift" valueReference="470" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.addendum_coefficient" valueReference="471" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.dedendum_coefficient" valueReference="472" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.mass" valueReference="473" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.inertia" valueReference="474" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.teeth" valueReference="475" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="23"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.normal_module" valueReference="476" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.00394"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.normal_pressure_angle" valueReference="477" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.helix_angle" valueReference="478" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.face_width" valueReference="479" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.profile_shift" valueReference="480" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.addendum_coefficient" valueReference="481" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.dedendum_coefficient" valueReference="482" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.mass" valueReference="483" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.inertia" valueReference="484" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.teeth" valueReference="485" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="98"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.normal_module" valueReference="486" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.normal_pressure_angle" valueReference="487" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.39269908169872414"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.helix_angle" valueReference="488" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.face_width" valueReference="489" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.048"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.profile_shift" valueReference="490" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.addendum_coefficient" valueReference="491" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.dedendum_coefficient" valueReference="492" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.mass" valueReference="493" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.inertia" valueReference="494" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.teeth" valueReference="495" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="23"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.normal_module" valueReference="496" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.00394"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.normal_pressure_angle" valueReference="497" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.helix_angle" valueReference="498" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.face_width" valueReference="499" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.profile_shift" valueReference="500" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.addendum_coefficient" valueReference="501" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.dedendum_coefficient" valueReference="502" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.mass" valueReference="503" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.inertia" valueReference="504" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="output.teeth" valueReference="505" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="215"/>
    </ScalarVariable>
    <ScalarVariable name="output.normal_module" valueReference="506" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.00394"/>
    </ScalarVariable>
    <ScalarVariable name="output.normal_pressure_angle" valueReference="507" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="output.helix_angle" valueReference="508" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="output.face_width" valueReference="509" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="output.profile_shift" valueReference="510" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="output.addendum_coefficient" valueReference="511" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="output.dedendum_coefficient" valueReference="512" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="output.mass" valueReference="513" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="output.inertia" valueReference="514" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion_support.kx" valueReference="515" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion_support.ky" valueReference="516" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion_support.damping_ratio" valueReference="517" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_support.kx" valueReference="518" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_support.ky" valueReference="519" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_support.damping_ratio" valueReference="520" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_support.kx" valueReference="521" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_support.ky" valueReference="522" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_support.damping_ratio" valueReference="523" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion_support.kx" valueReference="524" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion_support.ky" valueReference="525" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion_support.damping_ratio" valueReference="526" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_support.kx" valueReference="527" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_support.ky" valueReference="528" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_support.damping_ratio" valueReference="529" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_support.kx" valueReference="530" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_support.ky" valueReference="531" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_support.damping_ratio" valueReference="532" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="output_support.kx" valueReference="533" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="output_support.ky" valueReference="534" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="output_support.damping_ratio" valueReference="535" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_shaft.k" valueReference="536" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_shaft.damping_ratio" valueReference="537" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_shaft.k" valueReference="538" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_shaft.damping_ratio" valueReference="539" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_shaft.k" valueReference="540" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_shaft.damping_ratio" valueReference="541" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_shaft.k" valueReference="542" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_shaft.damping_ratio" valueReference="543" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.installation_angle" valueReference="544" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="2.229666846069016"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.center_distance" valueReference="545" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.k_mean" valueReference="546" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.k_scale" valueReference="547" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.ripple_scale" valueReference="548" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.te_scale" valueReference="549" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.te_amplitude" valueReference="550" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.te_phase" valueReference="551" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.ste_mean" valueReference="552" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.damping_ratio" valueReference="553" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.backlash" valueReference="554" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.phase" valueReference="555" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.installation_angle" valueReference="556" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="4.053518461110571"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.center_distance" valueReference="557" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.k_mean" valueReference="558" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.k_scale" valueReference="559" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.ripple_scale" valueReference="560" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.te_scale" valueReference="561" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.te_amplitude" valueReference="562" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.te_phase" valueReference="563" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.ste_mean" valueReference="564" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.damping_ratio" valueReference="565" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.backlash" valueReference="566" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.phase" valueReference="567" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.installation_angle" valueReference="568" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0.9119258075207771"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.center_distance" valueReference="569" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.k_mean" valueReference="570" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.k_scale" valueReference="571" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.ripple_scale" valueReference="572" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.te_scale" valueReference="573" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.te_amplitude" valueReference="574" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.te_phase" valueReference="575" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.ste_mean" valueReference="576" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.damping_ratio" valueReference="577" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.backlash" valueReference="578" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.phase" valueReference="579" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.installation_angle" valueReference="580" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="5.371259499658809"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.center_distance" valueReference="581" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.k_mean" valueReference="582" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.k_scale" valueReference="583" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.ripple_scale" valueReference="584" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.te_scale" valueReference="585" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.te_amplitude" valueReference="586" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.te_phase" valueReference="587" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.ste_mean" valueReference="588" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.damping_ratio" valueReference="589" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.backlash" valueReference="590" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.phase" valueReference="591" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.installation_angle" valueReference="592" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="3.4775772612449614"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.center_distance" valueReference="593" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.k_mean" valueReference="594" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.k_scale" valueReference="595" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.ripple_scale" valueReference="596" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.te_scale" valueReference="597" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.te_amplitude" valueReference="598" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.te_phase" valueReference="599" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.ste_mean" valueReference="600" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.damping_ratio" valueReference="601" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.backlash" valueReference="602" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.phase" valueReference="603" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.installation_angle" valueReference="604" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="2.805608045934625"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.center_distance" valueReference="605" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.k_mean" valueReference="606" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.k_scale" valueReference="607" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.ripple_scale" valueReference="608" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.te_scale" valueReference="609" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.te_amplitude" valueReference="610" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.te_phase" valueReference="611" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.ste_mean" valueReference="612" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.damping_ratio" valueReference="613" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.backlash" valueReference="614" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.phase" valueReference="615" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.installation_angle" valueReference="616" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="5.947200699524418"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.center_distance" valueReference="617" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.k_mean" valueReference="618" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.k_scale" valueReference="619" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.ripple_scale" valueReference="620" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.te_scale" valueReference="621" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.te_amplitude" valueReference="622" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.te_phase" valueReference="623" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.ste_mean" valueReference="624" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.damping_ratio" valueReference="625" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.backlash" valueReference="626" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.phase" valueReference="627" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.installation_angle" valueReference="628" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0.3359846076551684"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.center_distance" valueReference="629" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.k_mean" valueReference="630" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.k_scale" valueReference="631" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.ripple_scale" valueReference="632" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.te_scale" valueReference="633" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.te_amplitude" valueReference="634" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.te_phase" valueReference="635" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.ste_mean" valueReference="636" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.damping_ratio" valueReference="637" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.backlash" valueReference="638" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.phase" valueReference="639" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.shaft_k" valueReference="640" description="torsional stiffness of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.shaft_damping_ratio" valueReference="641" description="damping ratio of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.shaft_k" valueReference="642" description="torsional stiffness of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.shaft_damping_ratio" valueReference="643" description="damping ratio of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.inertia" valueReference="644" description="inertia of the port node" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="200"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.shaft_k" valueReference="645" description="torsional stiffness of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.shaft_damping_ratio" valueReference="646" description="damping ratio of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="solver.tolerance" valueReference="647" description="relative tolerance of the error-controlled integrator" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-14" max="0.01" start="1e-4"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method" valueReference="648" description="integration method: 1 Dormand-Prince 5(4) (explicit, the default), 2 TR-BDF2 (implicit, L-stable: for very stiff bearings)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.reaction_torque" valueReference="649" description="torque the train applies through port right_input to what drives it, -right_input.torque: the torque input of a torque-driven port of another FMU connected to this one (the OSP port group of right_input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.reaction_torque" valueReference="650" description="torque the train applies through port left_input to what drives it, -left_input.torque: the torque input of a torque-driven port of another FMU connected to this one (the OSP port group of left_input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="3" dependencies="" dependenciesKind=""/>
      <Unknown index="5" dependencies="4" dependenciesKind="dependent"/>
      <Unknown index="6" dependencies="" dependenciesKind=""/>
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
      <Unknown index="650" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="651" dependencies="4" dependenciesKind="dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="650"/>
      <Unknown index="651"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
