<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="AutomaticD4" guid="{3b5027eb-3c53-9867-8f8d-38f64c5c9c5e}" description="Eight-speed automatic transmission in D4 ([Su et al. 2019]): sets P1-P3, helical pairs G58, G47, G61, G2-11, clutches C2, C3, C4 closed" generationTool="geartrain 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="AutomaticD4" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  <DefaultExperiment startTime="0" stopTime="0.05" tolerance="2e-6" stepSize="1e-4"/>
  <ModelVariables>
    <ScalarVariable name="engine.speed" valueReference="0" description="prescribed speed at port engine" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5" start="209.43951023931953"/>
    </ScalarVariable>
    <ScalarVariable name="engine.torque" valueReference="1" description="torque the port shaft applies to the train at engine, positive in the forward sense of its member, the way it turns when the reference speed is positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="engine.angle" valueReference="2" description="angle of port node engine" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="wheels.torque" valueReference="3" description="torque applied at port wheels, positive in the forward sense of its member, the way it turns when the reference speed is positive (a load is negative)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1e10" max="1e10" start="-804.6"/>
    </ScalarVariable>
    <ScalarVariable name="wheels.speed" valueReference="4" description="speed of port node wheels" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="wheels.angle" valueReference="5" description="angle of port node wheels" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="G47.dte" valueReference="6" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G47.force" valueReference="7" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G47.stiffness" valueReference="8" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="G47.ste" valueReference="9" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G47.dte_rms" valueReference="10" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G47.dte_pp" valueReference="11" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G47.contact" valueReference="12" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="G47.force_max" valueReference="13" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G58.dte" valueReference="14" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G58.force" valueReference="15" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G58.stiffness" valueReference="16" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="G58.ste" valueReference="17" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G58.dte_rms" valueReference="18" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G58.dte_pp" valueReference="19" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G58.contact" valueReference="20" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="G58.force_max" valueReference="21" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G61.dte" valueReference="22" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G61.force" valueReference="23" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G61.stiffness" valueReference="24" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="G61.ste" valueReference="25" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G61.dte_rms" valueReference="26" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G61.dte_pp" valueReference="27" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G61.contact" valueReference="28" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="G61.force_max" valueReference="29" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G211.dte" valueReference="30" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G211.force" valueReference="31" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G211.stiffness" valueReference="32" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="G211.ste" valueReference="33" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G211.dte_rms" valueReference="34" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G211.dte_pp" valueReference="35" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G211.contact" valueReference="36" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="G211.force_max" valueReference="37" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].dte" valueReference="38" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].force" valueReference="39" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].stiffness" valueReference="40" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].ste" valueReference="41" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].dte_rms" valueReference="42" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].dte_pp" valueReference="43" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].contact" valueReference="44" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].force_max" valueReference="45" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].dte" valueReference="46" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].force" valueReference="47" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].stiffness" valueReference="48" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].ste" valueReference="49" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].dte_rms" valueReference="50" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].dte_pp" valueReference="51" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].contact" valueReference="52" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].force_max" valueReference="53" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].dte" valueReference="54" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].force" valueReference="55" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].stiffness" valueReference="56" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].ste" valueReference="57" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].dte_rms" valueReference="58" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].dte_pp" valueReference="59" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].contact" valueReference="60" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].force_max" valueReference="61" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].dte" valueReference="62" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].force" valueReference="63" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].stiffness" valueReference="64" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].ste" valueReference="65" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].dte_rms" valueReference="66" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].dte_pp" valueReference="67" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].contact" valueReference="68" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].force_max" valueReference="69" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].dte" valueReference="70" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].force" valueReference="71" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].stiffness" valueReference="72" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].ste" valueReference="73" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].dte_rms" valueReference="74" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].dte_pp" valueReference="75" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].contact" valueReference="76" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].force_max" valueReference="77" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].dte" valueReference="78" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].force" valueReference="79" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].stiffness" valueReference="80" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].ste" valueReference="81" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].dte_rms" valueReference="82" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].dte_pp" valueReference="83" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].contact" valueReference="84" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].force_max" valueReference="85" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].dte" valueReference="86" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].force" valueReference="87" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].stiffness" valueReference="88" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].ste" valueReference="89" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].dte_rms" valueReference="90" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].dte_pp" valueReference="91" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].contact" valueReference="92" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].force_max" valueReference="93" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].dte" valueReference="94" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].force" valueReference="95" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].stiffness" valueReference="96" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].ste" valueReference="97" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].dte_rms" valueReference="98" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].dte_pp" valueReference="99" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].contact" valueReference="100" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].force_max" valueReference="101" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].dte" valueReference="102" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].force" valueReference="103" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].stiffness" valueReference="104" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].ste" valueReference="105" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].dte_rms" valueReference="106" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].dte_pp" valueReference="107" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].contact" valueReference="108" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].force_max" valueReference="109" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].dte" valueReference="110" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].force" valueReference="111" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].stiffness" valueReference="112" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].ste" valueReference="113" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].dte_rms" valueReference="114" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].dte_pp" valueReference="115" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].contact" valueReference="116" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].force_max" valueReference="117" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].dte" valueReference="118" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].force" valueReference="119" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].stiffness" valueReference="120" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].ste" valueReference="121" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].dte_rms" valueReference="122" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].dte_pp" valueReference="123" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].contact" valueReference="124" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].force_max" valueReference="125" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].dte" valueReference="126" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].force" valueReference="127" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].stiffness" valueReference="128" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].ste" valueReference="129" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].dte_rms" valueReference="130" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].dte_pp" valueReference="131" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].contact" valueReference="132" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].force_max" valueReference="133" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].dte" valueReference="134" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].force" valueReference="135" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].stiffness" valueReference="136" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].ste" valueReference="137" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].dte_rms" valueReference="138" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].dte_pp" valueReference="139" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].contact" valueReference="140" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].force_max" valueReference="141" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].dte" valueReference="142" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].force" valueReference="143" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].stiffness" valueReference="144" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].ste" valueReference="145" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].dte_rms" valueReference="146" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].dte_pp" valueReference="147" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].contact" valueReference="148" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].force_max" valueReference="149" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].dte" valueReference="150" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].force" valueReference="151" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].stiffness" valueReference="152" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].ste" valueReference="153" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].dte_rms" valueReference="154" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].dte_pp" valueReference="155" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].contact" valueReference="156" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].force_max" valueReference="157" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].dte" valueReference="158" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].force" valueReference="159" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].stiffness" valueReference="160" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].ste" valueReference="161" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].dte_rms" valueReference="162" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].dte_pp" valueReference="163" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].contact" valueReference="164" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].force_max" valueReference="165" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].dte" valueReference="166" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].force" valueReference="167" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].stiffness" valueReference="168" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].ste" valueReference="169" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].dte_rms" valueReference="170" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].dte_pp" valueReference="171" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].contact" valueReference="172" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].force_max" valueReference="173" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].dte" valueReference="174" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].force" valueReference="175" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].stiffness" valueReference="176" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].ste" valueReference="177" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].dte_rms" valueReference="178" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].dte_pp" valueReference="179" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].contact" valueReference="180" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].force_max" valueReference="181" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G5_bearing.fx" valueReference="182" description="force bearing G5_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G5_bearing.fy" valueReference="183" description="force bearing G5_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G5_bearing.fz" valueReference="184" description="force bearing G5_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G6_bearing.fx" valueReference="185" description="force bearing G6_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G6_bearing.fy" valueReference="186" description="force bearing G6_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G6_bearing.fz" valueReference="187" description="force bearing G6_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G1_bearing.fx" valueReference="188" description="force bearing G1_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G1_bearing.fy" valueReference="189" description="force bearing G1_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G1_bearing.fz" valueReference="190" description="force bearing G1_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G2_bearing.fx" valueReference="191" description="force bearing G2_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G2_bearing.fy" valueReference="192" description="force bearing G2_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G2_bearing.fz" valueReference="193" description="force bearing G2_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G11_bearing.fx" valueReference="194" description="force bearing G11_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G11_bearing.fy" valueReference="195" description="force bearing G11_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G11_bearing.fz" valueReference="196" description="force bearing G11_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="R1_G4_bearing.fx" valueReference="197" description="force bearing R1_G4_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="R1_G4_bearing.fy" valueReference="198" description="force bearing R1_G4_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="R1_G4_bearing.fz" valueReference="199" description="force bearing R1_G4_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="S2_G7_bearing.fx" valueReference="200" description="force bearing S2_G7_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="S2_G7_bearing.fy" valueReference="201" description="force bearing S2_G7_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="S2_G7_bearing.fz" valueReference="202" description="force bearing S2_G7_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="R2_G8_bearing.fx" valueReference="203" description="force bearing R2_G8_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="R2_G8_bearing.fy" valueReference="204" description="force bearing R2_G8_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="R2_G8_bearing.fz" valueReference="205" description="force bearing R2_G8_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="S1_bearing.fx" valueReference="206" description="force bearing S1_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="S1_bearing.fy" valueReference="207" description="force bearing S1_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="S1_bearing.fz" valueReference="208" description="force bearing S1_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="S3_bearing.fx" valueReference="209" description="force bearing S3_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="S3_bearing.fy" valueReference="210" description="force bearing S3_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="S3_bearing.fz" valueReference="211" description="force bearing S3_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="R3_bearing.fx" valueReference="212" description="force bearing R3_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="R3_bearing.fy" valueReference="213" description="force bearing R3_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="R3_bearing.fz" valueReference="214" description="force bearing R3_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G4.x" valueReference="215" description="translation of the body of gear G4 along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G4.y" valueReference="216" description="translation of the body of gear G4 along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G4.z" valueReference="217" description="translation of the body of gear G4 along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G4.speed" valueReference="218" description="speed of gear G4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="G7.x" valueReference="219" description="translation of the body of gear G7 along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G7.y" valueReference="220" description="translation of the body of gear G7 along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G7.z" valueReference="221" description="translation of the body of gear G7 along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G7.speed" valueReference="222" description="speed of gear G7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="G5.x" valueReference="223" description="translation of the body of gear G5 along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G5.y" valueReference="224" description="translation of the body of gear G5 along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G5.z" valueReference="225" description="translation of the body of gear G5 along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G5.speed" valueReference="226" description="speed of gear G5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="G8.x" valueReference="227" description="translation of the body of gear G8 along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G8.y" valueReference="228" description="translation of the body of gear G8 along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G8.z" valueReference="229" description="translation of the body of gear G8 along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G8.speed" valueReference="230" description="speed of gear G8" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="G6.x" valueReference="231" description="translation of the body of gear G6 along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G6.y" valueReference="232" description="translation of the body of gear G6 along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G6.z" valueReference="233" description="translation of the body of gear G6 along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G6.speed" valueReference="234" description="speed of gear G6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="G1.x" valueReference="235" description="translation of the body of gear G1 along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G1.y" valueReference="236" description="translation of the body of gear G1 along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G1.z" valueReference="237" description="translation of the body of gear G1 along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G1.speed" valueReference="238" description="speed of gear G1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="G2.x" valueReference="239" description="translation of the body of gear G2 along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G2.y" valueReference="240" description="translation of the body of gear G2 along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G2.z" valueReference="241" description="translation of the body of gear G2 along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G2.speed" valueReference="242" description="speed of gear G2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="G11.x" valueReference="243" description="translation of the body of gear G11 along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G11.y" valueReference="244" description="translation of the body of gear G11 along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G11.z" valueReference="245" description="translation of the body of gear G11 along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G11.speed" valueReference="246" description="speed of gear G11" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="S1.x" valueReference="247" description="translation of the body of gear S1 along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S1.y" valueReference="248" description="translation of the body of gear S1 along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S1.z" valueReference="249" description="translation of the body of gear S1 along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S1.speed" valueReference="250" description="speed of gear S1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="R1.x" valueReference="251" description="translation of the body of gear R1 along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R1.y" valueReference="252" description="translation of the body of gear R1 along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R1.z" valueReference="253" description="translation of the body of gear R1 along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R1.speed" valueReference="254" description="speed of gear R1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="S2.x" valueReference="255" description="translation of the body of gear S2 along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S2.y" valueReference="256" description="translation of the body of gear S2 along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S2.z" valueReference="257" description="translation of the body of gear S2 along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S2.speed" valueReference="258" description="speed of gear S2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="R2.x" valueReference="259" description="translation of the body of gear R2 along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R2.y" valueReference="260" description="translation of the body of gear R2 along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R2.z" valueReference="261" description="translation of the body of gear R2 along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R2.speed" valueReference="262" description="speed of gear R2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="S3.x" valueReference="263" description="translation of the body of gear S3 along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S3.y" valueReference="264" description="translation of the body of gear S3 along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S3.z" valueReference="265" description="translation of the body of gear S3 along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S3.speed" valueReference="266" description="speed of gear S3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="R3.x" valueReference="267" description="translation of the body of gear R3 along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R3.y" valueReference="268" description="translation of the body of gear R3 along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R3.z" valueReference="269" description="translation of the body of gear R3 along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R3.speed" valueReference="270" description="speed of gear R3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].x" valueReference="271" description="translation of the body of gear P1.planet[1] along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].y" valueReference="272" description="translation of the body of gear P1.planet[1] along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].z" valueReference="273" description="translation of the body of gear P1.planet[1] along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].speed" valueReference="274" description="speed of gear P1.planet[1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].x" valueReference="275" description="translation of the body of gear P1.planet[2] along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].y" valueReference="276" description="translation of the body of gear P1.planet[2] along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].z" valueReference="277" description="translation of the body of gear P1.planet[2] along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].speed" valueReference="278" description="speed of gear P1.planet[2]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].x" valueReference="279" description="translation of the body of gear P1.planet[3] along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].y" valueReference="280" description="translation of the body of gear P1.planet[3] along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].z" valueReference="281" description="translation of the body of gear P1.planet[3] along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].speed" valueReference="282" description="speed of gear P1.planet[3]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].x" valueReference="283" description="translation of the body of gear P2.planet[1] along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].y" valueReference="284" description="translation of the body of gear P2.planet[1] along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].z" valueReference="285" description="translation of the body of gear P2.planet[1] along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].speed" valueReference="286" description="speed of gear P2.planet[1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].x" valueReference="287" description="translation of the body of gear P2.planet[2] along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].y" valueReference="288" description="translation of the body of gear P2.planet[2] along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].z" valueReference="289" description="translation of the body of gear P2.planet[2] along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].speed" valueReference="290" description="speed of gear P2.planet[2]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].x" valueReference="291" description="translation of the body of gear P2.planet[3] along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].y" valueReference="292" description="translation of the body of gear P2.planet[3] along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].z" valueReference="293" description="translation of the body of gear P2.planet[3] along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].speed" valueReference="294" description="speed of gear P2.planet[3]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].x" valueReference="295" description="translation of the body of gear P3.planet[1] along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].y" valueReference="296" description="translation of the body of gear P3.planet[1] along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].z" valueReference="297" description="translation of the body of gear P3.planet[1] along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].speed" valueReference="298" description="speed of gear P3.planet[1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].x" valueReference="299" description="translation of the body of gear P3.planet[2] along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].y" valueReference="300" description="translation of the body of gear P3.planet[2] along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].z" valueReference="301" description="translation of the body of gear P3.planet[2] along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].speed" valueReference="302" description="speed of gear P3.planet[2]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].x" valueReference="303" description="translation of the body of gear P3.planet[3] along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].y" valueReference="304" description="translation of the body of gear P3.planet[3] along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].z" valueReference="305" description="translation of the body of gear P3.planet[3] along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].speed" valueReference="306" description="speed of gear P3.planet[3]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="H1.x" valueReference="307" description="translation of the body of carrier H1 along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="H1.y" valueReference="308" description="translation of the body of carrier H1 along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="H1.z" valueReference="309" description="translation of the body of carrier H1 along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="H1.speed" valueReference="310" description="speed of carrier H1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="H2.x" valueReference="311" description="translation of the body of carrier H2 along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="H2.y" valueReference="312" description="translation of the body of carrier H2 along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="H2.z" valueReference="313" description="translation of the body of carrier H2 along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="H2.speed" valueReference="314" description="speed of carrier H2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="H3.x" valueReference="315" description="translation of the body of carrier H3 along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="H3.y" valueReference="316" description="translation of the body of carrier H3 along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="H3.z" valueReference="317" description="translation of the body of carrier H3 along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="H3.speed" valueReference="318" description="speed of carrier H3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="C2.torque" valueReference="319" description="torque clutch C2 transmits from R2 to H3 (0 while open)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="C3.torque" valueReference="320" description="torque clutch C3 transmits from G4 to G5 (0 while open)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="C4.torque" valueReference="321" description="torque clutch C4 transmits from S1 to G6 (0 while open)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="C1.torque" valueReference="322" description="torque clutch C1 transmits from G5 to H1 (0 while open)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="B1.torque" valueReference="323" description="torque brake B1 takes from S1 to the housing (0 while open)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planets.load_sharing" valueReference="324" description="load sharing coefficient Omega: the largest N max(P_k) / sum max(P_k) over the tooth periods so far ([Double-input split n.d.] eq. 10-12)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planets.load_sharing_period" valueReference="325" description="N max(P_k) / sum max(P_k) over the last complete tooth period ([Double-input split n.d.] eq. 10)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planets.load_sharing" valueReference="326" description="load sharing coefficient Omega: the largest N max(P_k) / sum max(P_k) over the tooth periods so far ([Double-input split n.d.] eq. 10-12)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planets.load_sharing_period" valueReference="327" description="N max(P_k) / sum max(P_k) over the last complete tooth period ([Double-input split n.d.] eq. 10)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planets.load_sharing" valueReference="328" description="load sharing coefficient Omega: the largest N max(P_k) / sum max(P_k) over the tooth periods so far ([Double-input split n.d.] eq. 10-12)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planets.load_sharing_period" valueReference="329" description="N max(P_k) / sum max(P_k) over the last complete tooth period ([Double-input split n.d.] eq. 10)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].frequency" valueReference="330" description="natural frequency 1 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].torsional" valueReference="331" description="fraction of the kinetic energy of mode 1 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].lateral" valueReference="332" description="fraction of the kinetic energy of mode 1 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].axial" valueReference="333" description="fraction of the kinetic energy of mode 1 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].tilt" valueReference="334" description="fraction of the kinetic energy of mode 1 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].mesh_strain" valueReference="335" description="fraction of the strain energy of mode 1 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].bearing_strain" valueReference="336" description="fraction of the strain energy of mode 1 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].part" valueReference="337" description="part with the largest share of the kinetic energy of mode 1: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].frequency" valueReference="338" description="natural frequency 2 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].torsional" valueReference="339" description="fraction of the kinetic energy of mode 2 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].lateral" valueReference="340" description="fraction of the kinetic energy of mode 2 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].axial" valueReference="341" description="fraction of the kinetic energy of mode 2 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].tilt" valueReference="342" description="fraction of the kinetic energy of mode 2 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].mesh_strain" valueReference="343" description="fraction of the strain energy of mode 2 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].bearing_strain" valueReference="344" description="fraction of the strain energy of mode 2 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].part" valueReference="345" description="part with the largest share of the kinetic energy of mode 2: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].frequency" valueReference="346" description="natural frequency 3 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].torsional" valueReference="347" description="fraction of the kinetic energy of mode 3 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].lateral" valueReference="348" description="fraction of the kinetic energy of mode 3 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].axial" valueReference="349" description="fraction of the kinetic energy of mode 3 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].tilt" valueReference="350" description="fraction of the kinetic energy of mode 3 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].mesh_strain" valueReference="351" description="fraction of the strain energy of mode 3 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].bearing_strain" valueReference="352" description="fraction of the strain energy of mode 3 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].part" valueReference="353" description="part with the largest share of the kinetic energy of mode 3: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].frequency" valueReference="354" description="natural frequency 4 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].torsional" valueReference="355" description="fraction of the kinetic energy of mode 4 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].lateral" valueReference="356" description="fraction of the kinetic energy of mode 4 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].axial" valueReference="357" description="fraction of the kinetic energy of mode 4 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].tilt" valueReference="358" description="fraction of the kinetic energy of mode 4 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].mesh_strain" valueReference="359" description="fraction of the strain energy of mode 4 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].bearing_strain" valueReference="360" description="fraction of the strain energy of mode 4 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].part" valueReference="361" description="part with the largest share of the kinetic energy of mode 4: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].frequency" valueReference="362" description="natural frequency 5 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].torsional" valueReference="363" description="fraction of the kinetic energy of mode 5 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].lateral" valueReference="364" description="fraction of the kinetic energy of mode 5 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].axial" valueReference="365" description="fraction of the kinetic energy of mode 5 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].tilt" valueReference="366" description="fraction of the kinetic energy of mode 5 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].mesh_strain" valueReference="367" description="fraction of the strain energy of mode 5 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].bearing_strain" valueReference="368" description="fraction of the strain energy of mode 5 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].part" valueReference="369" description="part with the largest share of the kinetic energy of mode 5: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].frequency" valueReference="370" description="natural frequency 6 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].torsional" valueReference="371" description="fraction of the kinetic energy of mode 6 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].lateral" valueReference="372" description="fraction of the kinetic energy of mode 6 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].axial" valueReference="373" description="fraction of the kinetic energy of mode 6 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].tilt" valueReference="374" description="fraction of the kinetic energy of mode 6 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].mesh_strain" valueReference="375" description="fraction of the strain energy of mode 6 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].bearing_strain" valueReference="376" description="fraction of the strain energy of mode 6 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].part" valueReference="377" description="part with the largest share of the kinetic energy of mode 6: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].frequency" valueReference="378" description="natural frequency 7 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].torsional" valueReference="379" description="fraction of the kinetic energy of mode 7 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].lateral" valueReference="380" description="fraction of the kinetic energy of mode 7 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].axial" valueReference="381" description="fraction of the kinetic energy of mode 7 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].tilt" valueReference="382" description="fraction of the kinetic energy of mode 7 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].mesh_strain" valueReference="383" description="fraction of the strain energy of mode 7 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].bearing_strain" valueReference="384" description="fraction of the strain energy of mode 7 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].part" valueReference="385" description="part with the largest share of the kinetic energy of mode 7: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].frequency" valueReference="386" description="natural frequency 8 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].torsional" valueReference="387" description="fraction of the kinetic energy of mode 8 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].lateral" valueReference="388" description="fraction of the kinetic energy of mode 8 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].axial" valueReference="389" description="fraction of the kinetic energy of mode 8 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].tilt" valueReference="390" description="fraction of the kinetic energy of mode 8 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].mesh_strain" valueReference="391" description="fraction of the strain energy of mode 8 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].bearing_strain" valueReference="392" description="fraction of the strain energy of mode 8 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].part" valueReference="393" description="part with the largest share of the kinetic energy of mode 8: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].frequency" valueReference="394" description="natural frequency 9 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].torsional" valueReference="395" description="fraction of the kinetic energy of mode 9 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].lateral" valueReference="396" description="fraction of the kinetic energy of mode 9 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].axial" valueReference="397" description="fraction of the kinetic energy of mode 9 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].tilt" valueReference="398" description="fraction of the kinetic energy of mode 9 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].mesh_strain" valueReference="399" description="fraction of the strain energy of mode 9 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].bearing_strain" valueReference="400" description="fraction of the strain energy of mode 9 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].part" valueReference="401" description="part with the largest share of the kinetic energy of mode 9: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].frequency" valueReference="402" description="natural frequency 10 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].torsional" valueReference="403" description="fraction of the kinetic energy of mode 10 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].lateral" valueReference="404" description="fraction of the kinetic energy of mode 10 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].axial" valueReference="405" description="fraction of the kinetic energy of mode 10 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].tilt" valueReference="406" description="fraction of the kinetic energy of mode 10 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].mesh_strain" valueReference="407" description="fraction of the strain energy of mode 10 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].bearing_strain" valueReference="408" description="fraction of the strain energy of mode 10 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].part" valueReference="409" description="part with the largest share of the kinetic energy of mode 10: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].frequency" valueReference="410" description="natural frequency 11 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].torsional" valueReference="411" description="fraction of the kinetic energy of mode 11 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].lateral" valueReference="412" description="fraction of the kinetic energy of mode 11 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].axial" valueReference="413" description="fraction of the kinetic energy of mode 11 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].tilt" valueReference="414" description="fraction of the kinetic energy of mode 11 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].mesh_strain" valueReference="415" description="fraction of the strain energy of mode 11 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].bearing_strain" valueReference="416" description="fraction of the strain energy of mode 11 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].part" valueReference="417" description="part with the largest share of the kinetic energy of mode 11: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].frequency" valueReference="418" description="natural frequency 12 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].torsional" valueReference="419" description="fraction of the kinetic energy of mode 12 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].lateral" valueReference="420" description="fraction of the kinetic energy of mode 12 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].axial" valueReference="421" description="fraction of the kinetic energy of mode 12 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].tilt" valueReference="422" description="fraction of the kinetic energy of mode 12 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].mesh_strain" valueReference="423" description="fraction of the strain energy of mode 12 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].bearing_strain" valueReference="424" description="fraction of the strain energy of mode 12 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].part" valueReference="425" description="part with the largest share of the kinetic energy of mode 12: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].frequency" valueReference="426" description="natural frequency 13 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].torsional" valueReference="427" description="fraction of the kinetic energy of mode 13 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].lateral" valueReference="428" description="fraction of the kinetic energy of mode 13 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].axial" valueReference="429" description="fraction of the kinetic energy of mode 13 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].tilt" valueReference="430" description="fraction of the kinetic energy of mode 13 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].mesh_strain" valueReference="431" description="fraction of the strain energy of mode 13 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].bearing_strain" valueReference="432" description="fraction of the strain energy of mode 13 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].part" valueReference="433" description="part with the largest share of the kinetic energy of mode 13: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].frequency" valueReference="434" description="natural frequency 14 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].torsional" valueReference="435" description="fraction of the kinetic energy of mode 14 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].lateral" valueReference="436" description="fraction of the kinetic energy of mode 14 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].axial" valueReference="437" description="fraction of the kinetic energy of mode 14 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].tilt" valueReference="438" description="fraction of the kinetic energy of mode 14 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].mesh_strain" valueReference="439" description="fraction of the strain energy of mode 14 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].bearing_strain" valueReference="440" description="fraction of the strain energy of mode 14 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].part" valueReference="441" description="part with the largest share of the kinetic energy of mode 14: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].frequency" valueReference="442" description="natural frequency 15 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].torsional" valueReference="443" description="fraction of the kinetic energy of mode 15 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].lateral" valueReference="444" description="fraction of the kinetic energy of mode 15 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].axial" valueReference="445" description="fraction of the kinetic energy of mode 15 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].tilt" valueReference="446" description="fraction of the kinetic energy of mode 15 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].mesh_strain" valueReference="447" description="fraction of the strain energy of mode 15 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].bearing_strain" valueReference="448" description="fraction of the strain energy of mode 15 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].part" valueReference="449" description="part with the largest share of the kinetic energy of mode 15: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].frequency" valueReference="450" description="natural frequency 16 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].torsional" valueReference="451" description="fraction of the kinetic energy of mode 16 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].lateral" valueReference="452" description="fraction of the kinetic energy of mode 16 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].axial" valueReference="453" description="fraction of the kinetic energy of mode 16 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].tilt" valueReference="454" description="fraction of the kinetic energy of mode 16 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].mesh_strain" valueReference="455" description="fraction of the strain energy of mode 16 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].bearing_strain" valueReference="456" description="fraction of the strain energy of mode 16 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].part" valueReference="457" description="part with the largest share of the kinetic energy of mode 16: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].frequency" valueReference="458" description="natural frequency 17 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].torsional" valueReference="459" description="fraction of the kinetic energy of mode 17 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].lateral" valueReference="460" description="fraction of the kinetic energy of mode 17 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].axial" valueReference="461" description="fraction of the kinetic energy of mode 17 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].tilt" valueReference="462" description="fraction of the kinetic energy of mode 17 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].mesh_strain" valueReference="463" description="fraction of the strain energy of mode 17 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].bearing_strain" valueReference="464" description="fraction of the strain energy of mode 17 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].part" valueReference="465" description="part with the largest share of the kinetic energy of mode 17: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].frequency" valueReference="466" description="natural frequency 18 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].torsional" valueReference="467" description="fraction of the kinetic energy of mode 18 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].lateral" valueReference="468" description="fraction of the kinetic energy of mode 18 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].axial" valueReference="469" description="fraction of the kinetic energy of mode 18 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].tilt" valueReference="470" description="fraction of the kinetic energy of mode 18 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].mesh_strain" valueReference="471" description="fraction of the strain energy of mode 18 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].bearing_strain" valueReference="472" description="fraction of the strain energy of mode 18 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].part" valueReference="473" description="part with the largest share of the kinetic energy of mode 18: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].frequency" valueReference="474" description="natural frequency 19 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].torsional" valueReference="475" description="fraction of the kinetic energy of mode 19 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].lateral" valueReference="476" description="fraction of the kinetic energy of mode 19 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].axial" valueReference="477" description="fraction of the kinetic energy of mode 19 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].tilt" valueReference="478" description="fraction of the kinetic energy of mode 19 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].mesh_strain" valueReference="479" description="fraction of the strain energy of mode 19 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].bearing_strain" valueReference="480" description="fraction of the strain energy of mode 19 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].part" valueReference="481" description="part with the largest share of the kinetic energy of mode 19: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].frequency" valueReference="482" description="natural frequency 20 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].torsional" valueReference="483" description="fraction of the kinetic energy of mode 20 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].lateral" valueReference="484" description="fraction of the kinetic energy of mode 20 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].axial" valueReference="485" description="fraction of the kinetic energy of mode 20 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].tilt" valueReference="486" description="fraction of the kinetic energy of mode 20 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].mesh_strain" valueReference="487" description="fraction of the strain energy of mode 20 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].bearing_strain" valueReference="488" description="fraction of the strain energy of mode 20 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].part" valueReference="489" description="part with the largest share of the kinetic energy of mode 20: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].frequency" valueReference="490" description="natural frequency 21 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].torsional" valueReference="491" description="fraction of the kinetic energy of mode 21 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].lateral" valueReference="492" description="fraction of the kinetic energy of mode 21 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].axial" valueReference="493" description="fraction of the kinetic energy of mode 21 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].tilt" valueReference="494" description="fraction of the kinetic energy of mode 21 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].mesh_strain" valueReference="495" description="fraction of the strain energy of mode 21 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].bearing_strain" valueReference="496" description="fraction of the strain energy of mode 21 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].part" valueReference="497" description="part with the largest share of the kinetic energy of mode 21: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].frequency" valueReference="498" description="natural frequency 22 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].torsional" valueReference="499" description="fraction of the kinetic energy of mode 22 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].lateral" valueReference="500" description="fraction of the kinetic energy of mode 22 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].axial" valueReference="501" description="fraction of the kinetic energy of mode 22 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].tilt" valueReference="502" description="fraction of the kinetic energy of mode 22 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].mesh_strain" valueReference="503" description="fraction of the strain energy of mode 22 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].bearing_strain" valueReference="504" description="fraction of the strain energy of mode 22 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].part" valueReference="505" description="part with the largest share of the kinetic energy of mode 22: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].frequency" valueReference="506" description="natural frequency 23 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].torsional" valueReference="507" description="fraction of the kinetic energy of mode 23 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].lateral" valueReference="508" description="fraction of the kinetic energy of mode 23 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].axial" valueReference="509" description="fraction of the kinetic energy of mode 23 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].tilt" valueReference="510" description="fraction of the kinetic energy of mode 23 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].mesh_strain" valueReference="511" description="fraction of the strain energy of mode 23 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].bearing_strain" valueReference="512" description="fraction of the strain energy of mode 23 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].part" valueReference="513" description="part with the largest share of the kinetic energy of mode 23: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].frequency" valueReference="514" description="natural frequency 24 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].torsional" valueReference="515" description="fraction of the kinetic energy of mode 24 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].lateral" valueReference="516" description="fraction of the kinetic energy of mode 24 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].axial" valueReference="517" description="fraction of the kinetic energy of mode 24 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].tilt" valueReference="518" description="fraction of the kinetic energy of mode 24 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].mesh_strain" valueReference="519" description="fraction of the strain energy of mode 24 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].bearing_strain" valueReference="520" description="fraction of the strain energy of mode 24 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].part" valueReference="521" description="part with the largest share of the kinetic energy of mode 24: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].frequency" valueReference="522" description="natural frequency 25 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].torsional" valueReference="523" description="fraction of the kinetic energy of mode 25 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].lateral" valueReference="524" description="fraction of the kinetic energy of mode 25 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].axial" valueReference="525" description="fraction of the kinetic energy of mode 25 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].tilt" valueReference="526" description="fraction of the kinetic energy of mode 25 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].mesh_strain" valueReference="527" description="fraction of the strain energy of mode 25 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].bearing_strain" valueReference="528" description="fraction of the strain energy of mode 25 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].part" valueReference="529" description="part with the largest share of the kinetic energy of mode 25: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].frequency" valueReference="530" description="natural frequency 26 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].torsional" valueReference="531" description="fraction of the kinetic energy of mode 26 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].lateral" valueReference="532" description="fraction of the kinetic energy of mode 26 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].axial" valueReference="533" description="fraction of the kinetic energy of mode 26 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].tilt" valueReference="534" description="fraction of the kinetic energy of mode 26 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].mesh_strain" valueReference="535" description="fraction of the strain energy of mode 26 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].bearing_strain" valueReference="536" description="fraction of the strain energy of mode 26 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].part" valueReference="537" description="part with the largest share of the kinetic energy of mode 26: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].frequency" valueReference="538" description="natural frequency 27 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].torsional" valueReference="539" description="fraction of the kinetic energy of mode 27 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].lateral" valueReference="540" description="fraction of the kinetic energy of mode 27 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].axial" valueReference="541" description="fraction of the kinetic energy of mode 27 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].tilt" valueReference="542" description="fraction of the kinetic energy of mode 27 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].mesh_strain" valueReference="543" description="fraction of the strain energy of mode 27 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].bearing_strain" valueReference="544" description="fraction of the strain energy of mode 27 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].part" valueReference="545" description="part with the largest share of the kinetic energy of mode 27: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].frequency" valueReference="546" description="natural frequency 28 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].torsional" valueReference="547" description="fraction of the kinetic energy of mode 28 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].lateral" valueReference="548" description="fraction of the kinetic energy of mode 28 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].axial" valueReference="549" description="fraction of the kinetic energy of mode 28 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].tilt" valueReference="550" description="fraction of the kinetic energy of mode 28 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].mesh_strain" valueReference="551" description="fraction of the strain energy of mode 28 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].bearing_strain" valueReference="552" description="fraction of the strain energy of mode 28 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].part" valueReference="553" description="part with the largest share of the kinetic energy of mode 28: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].frequency" valueReference="554" description="natural frequency 29 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].torsional" valueReference="555" description="fraction of the kinetic energy of mode 29 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].lateral" valueReference="556" description="fraction of the kinetic energy of mode 29 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].axial" valueReference="557" description="fraction of the kinetic energy of mode 29 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].tilt" valueReference="558" description="fraction of the kinetic energy of mode 29 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].mesh_strain" valueReference="559" description="fraction of the strain energy of mode 29 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].bearing_strain" valueReference="560" description="fraction of the strain energy of mode 29 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].part" valueReference="561" description="part with the largest share of the kinetic energy of mode 29: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].frequency" valueReference="562" description="natural frequency 30 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].torsional" valueReference="563" description="fraction of the kinetic energy of mode 30 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].lateral" valueReference="564" description="fraction of the kinetic energy of mode 30 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].axial" valueReference="565" description="fraction of the kinetic energy of mode 30 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].tilt" valueReference="566" description="fraction of the kinetic energy of mode 30 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].mesh_strain" valueReference="567" description="fraction of the strain energy of mode 30 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].bearing_strain" valueReference="568" description="fraction of the strain energy of mode 30 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].part" valueReference="569" description="part with the largest share of the kinetic energy of mode 30: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].frequency" valueReference="570" description="natural frequency 31 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].torsional" valueReference="571" description="fraction of the kinetic energy of mode 31 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].lateral" valueReference="572" description="fraction of the kinetic energy of mode 31 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].axial" valueReference="573" description="fraction of the kinetic energy of mode 31 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].tilt" valueReference="574" description="fraction of the kinetic energy of mode 31 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].mesh_strain" valueReference="575" description="fraction of the strain energy of mode 31 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].bearing_strain" valueReference="576" description="fraction of the strain energy of mode 31 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].part" valueReference="577" description="part with the largest share of the kinetic energy of mode 31: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].frequency" valueReference="578" description="natural frequency 32 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].torsional" valueReference="579" description="fraction of the kinetic energy of mode 32 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].lateral" valueReference="580" description="fraction of the kinetic energy of mode 32 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].axial" valueReference="581" description="fraction of the kinetic energy of mode 32 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].tilt" valueReference="582" description="fraction of the kinetic energy of mode 32 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].mesh_strain" valueReference="583" description="fraction of the strain energy of mode 32 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].bearing_strain" valueReference="584" description="fraction of the strain energy of mode 32 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].part" valueReference="585" description="part with the largest share of the kinetic energy of mode 32: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].frequency" valueReference="586" description="natural frequency 33 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].torsional" valueReference="587" description="fraction of the kinetic energy of mode 33 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].lateral" valueReference="588" description="fraction of the kinetic energy of mode 33 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].axial" valueReference="589" description="fraction of the kinetic energy of mode 33 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].tilt" valueReference="590" description="fraction of the kinetic energy of mode 33 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].mesh_strain" valueReference="591" description="fraction of the strain energy of mode 33 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].bearing_strain" valueReference="592" description="fraction of the strain energy of mode 33 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].part" valueReference="593" description="part with the largest share of the kinetic energy of mode 33: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[34].frequency" valueReference="594" description="natural frequency 34 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[34].torsional" valueReference="595" description="fraction of the kinetic energy of mode 34 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[34].lateral" valueReference="596" description="fraction of the kinetic energy of mode 34 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[34].axial" valueReference="597" description="fraction of the kinetic energy of mode 34 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[34].tilt" valueReference="598" description="fraction of the kinetic energy of mode 34 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[34].mesh_strain" valueReference="599" description="fraction of the strain energy of mode 34 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[34].bearing_strain" valueReference="600" description="fraction of the strain energy of mode 34 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[34].part" valueReference="601" description="part with the largest share of the kinetic energy of mode 34: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[35].frequency" valueReference="602" description="natural frequency 35 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[35].torsional" valueReference="603" description="fraction of the kinetic energy of mode 35 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[35].lateral" valueReference="604" description="fraction of the kinetic energy of mode 35 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[35].axial" valueReference="605" description="fraction of the kinetic energy of mode 35 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[35].tilt" valueReference="606" description="fraction of the kinetic energy of mode 35 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[35].mesh_strain" valueReference="607" description="fraction of the strain energy of mode 35 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[35].bearing_strain" valueReference="608" description="fraction of the strain energy of mode 35 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[35].part" valueReference="609" description="part with the largest share of the kinetic energy of mode 35: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[36].frequency" valueReference="610" description="natural frequency 36 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[36].torsional" valueReference="611" description="fraction of the kinetic energy of mode 36 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[36].lateral" valueReference="612" description="fraction of the kinetic energy of mode 36 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[36].axial" valueReference="613" description="fraction of the kinetic energy of mode 36 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[36].tilt" valueReference="614" description="fraction of the kinetic energy of mode 36 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[36].mesh_strain" valueReference="615" description="fraction of the strain energy of mode 36 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[36].bearing_strain" valueReference="616" description="fraction of the strain energy of mode 36 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[36].part" valueReference="617" description="part with the largest share of the kinetic energy of mode 36: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[37].frequency" valueReference="618" description="natural frequency 37 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[37].torsional" valueReference="619" description="fraction of the kinetic energy of mode 37 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[37].lateral" valueReference="620" description="fraction of the kinetic energy of mode 37 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[37].axial" valueReference="621" description="fraction of the kinetic energy of mode 37 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[37].tilt" valueReference="622" description="fraction of the kinetic energy of mode 37 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[37].mesh_strain" valueReference="623" description="fraction of the strain energy of mode 37 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[37].bearing_strain" valueReference="624" description="fraction of the strain energy of mode 37 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[37].part" valueReference="625" description="part with the largest share of the kinetic energy of mode 37: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[38].frequency" valueReference="626" description="natural frequency 38 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[38].torsional" valueReference="627" description="fraction of the kinetic energy of mode 38 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[38].lateral" valueReference="628" description="fraction of the kinetic energy of mode 38 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[38].axial" valueReference="629" description="fraction of the kinetic energy of mode 38 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[38].tilt" valueReference="630" description="fraction of the kinetic energy of mode 38 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[38].mesh_strain" valueReference="631" description="fraction of the strain energy of mode 38 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[38].bearing_strain" valueReference="632" description="fraction of the strain energy of mode 38 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[38].part" valueReference="633" description="part with the largest share of the kinetic energy of mode 38: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[39].frequency" valueReference="634" description="natural frequency 39 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[39].torsional" valueReference="635" description="fraction of the kinetic energy of mode 39 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[39].lateral" valueReference="636" description="fraction of the kinetic energy of mode 39 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[39].axial" valueReference="637" description="fraction of the kinetic energy of mode 39 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[39].tilt" valueReference="638" description="fraction of the kinetic energy of mode 39 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[39].mesh_strain" valueReference="639" description="fraction of the strain energy of mode 39 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[39].bearing_strain" valueReference="640" description="fraction of the strain energy of mode 39 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[39].part" valueReference="641" description="part with the largest share of the kinetic energy of mode 39: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[40].frequency" valueReference="642" description="natural frequency 40 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[40].torsional" valueReference="643" description="fraction of the kinetic energy of mode 40 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[40].lateral" valueReference="644" description="fraction of the kinetic energy of mode 40 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[40].axial" valueReference="645" description="fraction of the kinetic energy of mode 40 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[40].tilt" valueReference="646" description="fraction of the kinetic energy of mode 40 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[40].mesh_strain" valueReference="647" description="fraction of the strain energy of mode 40 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[40].bearing_strain" valueReference="648" description="fraction of the strain energy of mode 40 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[40].part" valueReference="649" description="part with the largest share of the kinetic energy of mode 40: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[41].frequency" valueReference="650" description="natural frequency 41 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[41].torsional" valueReference="651" description="fraction of the kinetic energy of mode 41 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[41].lateral" valueReference="652" description="fraction of the kinetic energy of mode 41 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[41].axial" valueReference="653" description="fraction of the kinetic energy of mode 41 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[41].tilt" valueReference="654" description="fraction of the kinetic energy of mode 41 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[41].mesh_strain" valueReference="655" description="fraction of the strain energy of mode 41 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[41].bearing_strain" valueReference="656" description="fraction of the strain energy of mode 41 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[41].part" valueReference="657" description="part with the largest share of the kinetic energy of mode 41: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[42].frequency" valueReference="658" description="natural frequency 42 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[42].torsional" valueReference="659" description="fraction of the kinetic energy of mode 42 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[42].lateral" valueReference="660" description="fraction of the kinetic energy of mode 42 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[42].axial" valueReference="661" description="fraction of the kinetic energy of mode 42 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[42].tilt" valueReference="662" description="fraction of the kinetic energy of mode 42 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[42].mesh_strain" valueReference="663" description="fraction of the strain energy of mode 42 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[42].bearing_strain" valueReference="664" description="fraction of the strain energy of mode 42 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[42].part" valueReference="665" description="part with the largest share of the kinetic energy of mode 42: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[43].frequency" valueReference="666" description="natural frequency 43 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[43].torsional" valueReference="667" description="fraction of the kinetic energy of mode 43 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[43].lateral" valueReference="668" description="fraction of the kinetic energy of mode 43 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[43].axial" valueReference="669" description="fraction of the kinetic energy of mode 43 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[43].tilt" valueReference="670" description="fraction of the kinetic energy of mode 43 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[43].mesh_strain" valueReference="671" description="fraction of the strain energy of mode 43 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[43].bearing_strain" valueReference="672" description="fraction of the strain energy of mode 43 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[43].part" valueReference="673" description="part with the largest share of the kinetic energy of mode 43: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[44].frequency" valueReference="674" description="natural frequency 44 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[44].torsional" valueReference="675" description="fraction of the kinetic energy of mode 44 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[44].lateral" valueReference="676" description="fraction of the kinetic energy of mode 44 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[44].axial" valueReference="677" description="fraction of the kinetic energy of mode 44 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[44].tilt" valueReference="678" description="fraction of the kinetic energy of mode 44 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[44].mesh_strain" valueReference="679" description="fraction of the strain energy of mode 44 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[44].bearing_strain" valueReference="680" description="fraction of the strain energy of mode 44 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[44].part" valueReference="681" description="part with the largest share of the kinetic energy of mode 44: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[45].frequency" valueReference="682" description="natural frequency 45 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[45].torsional" valueReference="683" description="fraction of the kinetic energy of mode 45 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[45].lateral" valueReference="684" description="fraction of the kinetic energy of mode 45 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[45].axial" valueReference="685" description="fraction of the kinetic energy of mode 45 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[45].tilt" valueReference="686" description="fraction of the kinetic energy of mode 45 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[45].mesh_strain" valueReference="687" description="fraction of the strain energy of mode 45 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[45].bearing_strain" valueReference="688" description="fraction of the strain energy of mode 45 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[45].part" valueReference="689" description="part with the largest share of the kinetic energy of mode 45: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[46].frequency" valueReference="690" description="natural frequency 46 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[46].torsional" valueReference="691" description="fraction of the kinetic energy of mode 46 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[46].lateral" valueReference="692" description="fraction of the kinetic energy of mode 46 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[46].axial" valueReference="693" description="fraction of the kinetic energy of mode 46 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[46].tilt" valueReference="694" description="fraction of the kinetic energy of mode 46 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[46].mesh_strain" valueReference="695" description="fraction of the strain energy of mode 46 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[46].bearing_strain" valueReference="696" description="fraction of the strain energy of mode 46 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[46].part" valueReference="697" description="part with the largest share of the kinetic energy of mode 46: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[47].frequency" valueReference="698" description="natural frequency 47 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[47].torsional" valueReference="699" description="fraction of the kinetic energy of mode 47 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[47].lateral" valueReference="700" description="fraction of the kinetic energy of mode 47 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[47].axial" valueReference="701" description="fraction of the kinetic energy of mode 47 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[47].tilt" valueReference="702" description="fraction of the kinetic energy of mode 47 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[47].mesh_strain" valueReference="703" description="fraction of the strain energy of mode 47 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[47].bearing_strain" valueReference="704" description="fraction of the strain energy of mode 47 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[47].part" valueReference="705" description="part with the largest share of the kinetic energy of mode 47: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[48].frequency" valueReference="706" description="natural frequency 48 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[48].torsional" valueReference="707" description="fraction of the kinetic energy of mode 48 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[48].lateral" valueReference="708" description="fraction of the kinetic energy of mode 48 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[48].axial" valueReference="709" description="fraction of the kinetic energy of mode 48 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[48].tilt" valueReference="710" description="fraction of the kinetic energy of mode 48 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[48].mesh_strain" valueReference="711" description="fraction of the strain energy of mode 48 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[48].bearing_strain" valueReference="712" description="fraction of the strain energy of mode 48 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[48].part" valueReference="713" description="part with the largest share of the kinetic energy of mode 48: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[49].frequency" valueReference="714" description="natural frequency 49 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[49].torsional" valueReference="715" description="fraction of the kinetic energy of mode 49 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[49].lateral" valueReference="716" description="fraction of the kinetic energy of mode 49 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[49].axial" valueReference="717" description="fraction of the kinetic energy of mode 49 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[49].tilt" valueReference="718" description="fraction of the kinetic energy of mode 49 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[49].mesh_strain" valueReference="719" description="fraction of the strain energy of mode 49 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[49].bearing_strain" valueReference="720" description="fraction of the strain energy of mode 49 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[49].part" valueReference="721" description="part with the largest share of the kinetic energy of mode 49: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[50].frequency" valueReference="722" description="natural frequency 50 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[50].torsional" valueReference="723" description="fraction of the kinetic energy of mode 50 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[50].lateral" valueReference="724" description="fraction of the kinetic energy of mode 50 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[50].axial" valueReference="725" description="fraction of the kinetic energy of mode 50 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[50].tilt" valueReference="726" description="fraction of the kinetic energy of mode 50 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[50].mesh_strain" valueReference="727" description="fraction of the strain energy of mode 50 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[50].bearing_strain" valueReference="728" description="fraction of the strain energy of mode 50 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[50].part" valueReference="729" description="part with the largest share of the kinetic energy of mode 50: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[51].frequency" valueReference="730" description="natural frequency 51 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[51].torsional" valueReference="731" description="fraction of the kinetic energy of mode 51 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[51].lateral" valueReference="732" description="fraction of the kinetic energy of mode 51 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[51].axial" valueReference="733" description="fraction of the kinetic energy of mode 51 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[51].tilt" valueReference="734" description="fraction of the kinetic energy of mode 51 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[51].mesh_strain" valueReference="735" description="fraction of the strain energy of mode 51 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[51].bearing_strain" valueReference="736" description="fraction of the strain energy of mode 51 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[51].part" valueReference="737" description="part with the largest share of the kinetic energy of mode 51: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[52].frequency" valueReference="738" description="natural frequency 52 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[52].torsional" valueReference="739" description="fraction of the kinetic energy of mode 52 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[52].lateral" valueReference="740" description="fraction of the kinetic energy of mode 52 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[52].axial" valueReference="741" description="fraction of the kinetic energy of mode 52 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[52].tilt" valueReference="742" description="fraction of the kinetic energy of mode 52 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[52].mesh_strain" valueReference="743" description="fraction of the strain energy of mode 52 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[52].bearing_strain" valueReference="744" description="fraction of the strain energy of mode 52 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[52].part" valueReference="745" description="part with the largest share of the kinetic energy of mode 52: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[53].frequency" valueReference="746" description="natural frequency 53 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[53].torsional" valueReference="747" description="fraction of the kinetic energy of mode 53 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[53].lateral" valueReference="748" description="fraction of the kinetic energy of mode 53 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[53].axial" valueReference="749" description="fraction of the kinetic energy of mode 53 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[53].tilt" valueReference="750" description="fraction of the kinetic energy of mode 53 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[53].mesh_strain" valueReference="751" description="fraction of the strain energy of mode 53 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[53].bearing_strain" valueReference="752" description="fraction of the strain energy of mode 53 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[53].part" valueReference="753" description="part with the largest share of the kinetic energy of mode 53: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[54].frequency" valueReference="754" description="natural frequency 54 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[54].torsional" valueReference="755" description="fraction of the kinetic energy of mode 54 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[54].lateral" valueReference="756" description="fraction of the kinetic energy of mode 54 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[54].axial" valueReference="757" description="fraction of the kinetic energy of mode 54 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[54].tilt" valueReference="758" description="fraction of the kinetic energy of mode 54 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[54].mesh_strain" valueReference="759" description="fraction of the strain energy of mode 54 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[54].bearing_strain" valueReference="760" description="fraction of the strain energy of mode 54 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[54].part" valueReference="761" description="part with the largest share of the kinetic energy of mode 54: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[55].frequency" valueReference="762" description="natural frequency 55 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[55].torsional" valueReference="763" description="fraction of the kinetic energy of mode 55 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[55].lateral" valueReference="764" description="fraction of the kinetic energy of mode 55 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[55].axial" valueReference="765" description="fraction of the kinetic energy of mode 55 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[55].tilt" valueReference="766" description="fraction of the kinetic energy of mode 55 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[55].mesh_strain" valueReference="767" description="fraction of the strain energy of mode 55 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[55].bearing_strain" valueReference="768" description="fraction of the strain energy of mode 55 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[55].part" valueReference="769" description="part with the largest share of the kinetic energy of mode 55: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[56].frequency" valueReference="770" description="natural frequency 56 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[56].torsional" valueReference="771" description="fraction of the kinetic energy of mode 56 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[56].lateral" valueReference="772" description="fraction of the kinetic energy of mode 56 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[56].axial" valueReference="773" description="fraction of the kinetic energy of mode 56 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[56].tilt" valueReference="774" description="fraction of the kinetic energy of mode 56 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[56].mesh_strain" valueReference="775" description="fraction of the strain energy of mode 56 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[56].bearing_strain" valueReference="776" description="fraction of the strain energy of mode 56 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[56].part" valueReference="777" description="part with the largest share of the kinetic energy of mode 56: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[57].frequency" valueReference="778" description="natural frequency 57 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[57].torsional" valueReference="779" description="fraction of the kinetic energy of mode 57 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[57].lateral" valueReference="780" description="fraction of the kinetic energy of mode 57 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[57].axial" valueReference="781" description="fraction of the kinetic energy of mode 57 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[57].tilt" valueReference="782" description="fraction of the kinetic energy of mode 57 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[57].mesh_strain" valueReference="783" description="fraction of the strain energy of mode 57 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[57].bearing_strain" valueReference="784" description="fraction of the strain energy of mode 57 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[57].part" valueReference="785" description="part with the largest share of the kinetic energy of mode 57: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[58].frequency" valueReference="786" description="natural frequency 58 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[58].torsional" valueReference="787" description="fraction of the kinetic energy of mode 58 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[58].lateral" valueReference="788" description="fraction of the kinetic energy of mode 58 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[58].axial" valueReference="789" description="fraction of the kinetic energy of mode 58 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[58].tilt" valueReference="790" description="fraction of the kinetic energy of mode 58 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[58].mesh_strain" valueReference="791" description="fraction of the strain energy of mode 58 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[58].bearing_strain" valueReference="792" description="fraction of the strain energy of mode 58 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[58].part" valueReference="793" description="part with the largest share of the kinetic energy of mode 58: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[59].frequency" valueReference="794" description="natural frequency 59 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[59].torsional" valueReference="795" description="fraction of the kinetic energy of mode 59 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[59].lateral" valueReference="796" description="fraction of the kinetic energy of mode 59 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[59].axial" valueReference="797" description="fraction of the kinetic energy of mode 59 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[59].tilt" valueReference="798" description="fraction of the kinetic energy of mode 59 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[59].mesh_strain" valueReference="799" description="fraction of the strain energy of mode 59 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[59].bearing_strain" valueReference="800" description="fraction of the strain energy of mode 59 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[59].part" valueReference="801" description="part with the largest share of the kinetic energy of mode 59: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[60].frequency" valueReference="802" description="natural frequency 60 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[60].torsional" valueReference="803" description="fraction of the kinetic energy of mode 60 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[60].lateral" valueReference="804" description="fraction of the kinetic energy of mode 60 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[60].axial" valueReference="805" description="fraction of the kinetic energy of mode 60 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[60].tilt" valueReference="806" description="fraction of the kinetic energy of mode 60 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[60].mesh_strain" valueReference="807" description="fraction of the strain energy of mode 60 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[60].bearing_strain" valueReference="808" description="fraction of the strain energy of mode 60 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[60].part" valueReference="809" description="part with the largest share of the kinetic energy of mode 60: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[61].frequency" valueReference="810" description="natural frequency 61 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[61].torsional" valueReference="811" description="fraction of the kinetic energy of mode 61 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[61].lateral" valueReference="812" description="fraction of the kinetic energy of mode 61 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[61].axial" valueReference="813" description="fraction of the kinetic energy of mode 61 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[61].tilt" valueReference="814" description="fraction of the kinetic energy of mode 61 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[61].mesh_strain" valueReference="815" description="fraction of the strain energy of mode 61 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[61].bearing_strain" valueReference="816" description="fraction of the strain energy of mode 61 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[61].part" valueReference="817" description="part with the largest share of the kinetic energy of mode 61: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[62].frequency" valueReference="818" description="natural frequency 62 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[62].torsional" valueReference="819" description="fraction of the kinetic energy of mode 62 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[62].lateral" valueReference="820" description="fraction of the kinetic energy of mode 62 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[62].axial" valueReference="821" description="fraction of the kinetic energy of mode 62 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[62].tilt" valueReference="822" description="fraction of the kinetic energy of mode 62 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[62].mesh_strain" valueReference="823" description="fraction of the strain energy of mode 62 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[62].bearing_strain" valueReference="824" description="fraction of the strain energy of mode 62 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[62].part" valueReference="825" description="part with the largest share of the kinetic energy of mode 62: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[63].frequency" valueReference="826" description="natural frequency 63 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[63].torsional" valueReference="827" description="fraction of the kinetic energy of mode 63 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[63].lateral" valueReference="828" description="fraction of the kinetic energy of mode 63 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[63].axial" valueReference="829" description="fraction of the kinetic energy of mode 63 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[63].tilt" valueReference="830" description="fraction of the kinetic energy of mode 63 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[63].mesh_strain" valueReference="831" description="fraction of the strain energy of mode 63 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[63].bearing_strain" valueReference="832" description="fraction of the strain energy of mode 63 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[63].part" valueReference="833" description="part with the largest share of the kinetic energy of mode 63: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[64].frequency" valueReference="834" description="natural frequency 64 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[64].torsional" valueReference="835" description="fraction of the kinetic energy of mode 64 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[64].lateral" valueReference="836" description="fraction of the kinetic energy of mode 64 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[64].axial" valueReference="837" description="fraction of the kinetic energy of mode 64 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[64].tilt" valueReference="838" description="fraction of the kinetic energy of mode 64 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[64].mesh_strain" valueReference="839" description="fraction of the strain energy of mode 64 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[64].bearing_strain" valueReference="840" description="fraction of the strain energy of mode 64 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[64].part" valueReference="841" description="part with the largest share of the kinetic energy of mode 64: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[65].frequency" valueReference="842" description="natural frequency 65 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[65].torsional" valueReference="843" description="fraction of the kinetic energy of mode 65 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[65].lateral" valueReference="844" description="fraction of the kinetic energy of mode 65 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[65].axial" valueReference="845" description="fraction of the kinetic energy of mode 65 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[65].tilt" valueReference="846" description="fraction of the kinetic energy of mode 65 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[65].mesh_strain" valueReference="847" description="fraction of the strain energy of mode 65 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[65].bearing_strain" valueReference="848" description="fraction of the strain energy of mode 65 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[65].part" valueReference="849" description="part with the largest share of the kinetic energy of mode 65: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[66].frequency" valueReference="850" description="natural frequency 66 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[66].torsional" valueReference="851" description="fraction of the kinetic energy of mode 66 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[66].lateral" valueReference="852" description="fraction of the kinetic energy of mode 66 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[66].axial" valueReference="853" description="fraction of the kinetic energy of mode 66 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[66].tilt" valueReference="854" description="fraction of the kinetic energy of mode 66 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[66].mesh_strain" valueReference="855" description="fraction of the strain energy of mode 66 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[66].bearing_strain" valueReference="856" description="fraction of the strain energy of mode 66 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[66].part" valueReference="857" description="part with the largest share of the kinetic energy of mode 66: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[67].frequency" valueReference="858" description="natural frequency 67 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[67].torsional" valueReference="859" description="fraction of the kinetic energy of mode 67 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[67].lateral" valueReference="860" description="fraction of the kinetic energy of mode 67 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[67].axial" valueReference="861" description="fraction of the kinetic energy of mode 67 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[67].tilt" valueReference="862" description="fraction of the kinetic energy of mode 67 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[67].mesh_strain" valueReference="863" description="fraction of the strain energy of mode 67 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[67].bearing_strain" valueReference="864" description="fraction of the strain energy of mode 67 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[67].part" valueReference="865" description="part with the largest share of the kinetic energy of mode 67: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[68].frequency" valueReference="866" description="natural frequency 68 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[68].torsional" valueReference="867" description="fraction of the kinetic energy of mode 68 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[68].lateral" valueReference="868" description="fraction of the kinetic energy of mode 68 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[68].axial" valueReference="869" description="fraction of the kinetic energy of mode 68 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[68].tilt" valueReference="870" description="fraction of the kinetic energy of mode 68 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[68].mesh_strain" valueReference="871" description="fraction of the strain energy of mode 68 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[68].bearing_strain" valueReference="872" description="fraction of the strain energy of mode 68 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[68].part" valueReference="873" description="part with the largest share of the kinetic energy of mode 68: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[69].frequency" valueReference="874" description="natural frequency 69 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[69].torsional" valueReference="875" description="fraction of the kinetic energy of mode 69 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[69].lateral" valueReference="876" description="fraction of the kinetic energy of mode 69 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[69].axial" valueReference="877" description="fraction of the kinetic energy of mode 69 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[69].tilt" valueReference="878" description="fraction of the kinetic energy of mode 69 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[69].mesh_strain" valueReference="879" description="fraction of the strain energy of mode 69 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[69].bearing_strain" valueReference="880" description="fraction of the strain energy of mode 69 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[69].part" valueReference="881" description="part with the largest share of the kinetic energy of mode 69: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[70].frequency" valueReference="882" description="natural frequency 70 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[70].torsional" valueReference="883" description="fraction of the kinetic energy of mode 70 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[70].lateral" valueReference="884" description="fraction of the kinetic energy of mode 70 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[70].axial" valueReference="885" description="fraction of the kinetic energy of mode 70 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[70].tilt" valueReference="886" description="fraction of the kinetic energy of mode 70 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[70].mesh_strain" valueReference="887" description="fraction of the strain energy of mode 70 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[70].bearing_strain" valueReference="888" description="fraction of the strain energy of mode 70 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[70].part" valueReference="889" description="part with the largest share of the kinetic energy of mode 70: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[71].frequency" valueReference="890" description="natural frequency 71 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[71].torsional" valueReference="891" description="fraction of the kinetic energy of mode 71 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[71].lateral" valueReference="892" description="fraction of the kinetic energy of mode 71 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[71].axial" valueReference="893" description="fraction of the kinetic energy of mode 71 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[71].tilt" valueReference="894" description="fraction of the kinetic energy of mode 71 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[71].mesh_strain" valueReference="895" description="fraction of the strain energy of mode 71 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[71].bearing_strain" valueReference="896" description="fraction of the strain energy of mode 71 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[71].part" valueReference="897" description="part with the largest share of the kinetic energy of mode 71: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[72].frequency" valueReference="898" description="natural frequency 72 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[72].torsional" valueReference="899" description="fraction of the kinetic energy of mode 72 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[72].lateral" valueReference="900" description="fraction of the kinetic energy of mode 72 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[72].axial" valueReference="901" description="fraction of the kinetic energy of mode 72 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[72].tilt" valueReference="902" description="fraction of the kinetic energy of mode 72 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[72].mesh_strain" valueReference="903" description="fraction of the strain energy of mode 72 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[72].bearing_strain" valueReference="904" description="fraction of the strain energy of mode 72 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[72].part" valueReference="905" description="part with the largest share of the kinetic energy of mode 72: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[73].frequency" valueReference="906" description="natural frequency 73 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[73].torsional" valueReference="907" description="fraction of the kinetic energy of mode 73 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[73].lateral" valueReference="908" description="fraction of the kinetic energy of mode 73 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[73].axial" valueReference="909" description="fraction of the kinetic energy of mode 73 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[73].tilt" valueReference="910" description="fraction of the kinetic energy of mode 73 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[73].mesh_strain" valueReference="911" description="fraction of the strain energy of mode 73 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[73].bearing_strain" valueReference="912" description="fraction of the strain energy of mode 73 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[73].part" valueReference="913" description="part with the largest share of the kinetic energy of mode 73: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[74].frequency" valueReference="914" description="natural frequency 74 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[74].torsional" valueReference="915" description="fraction of the kinetic energy of mode 74 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[74].lateral" valueReference="916" description="fraction of the kinetic energy of mode 74 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[74].axial" valueReference="917" description="fraction of the kinetic energy of mode 74 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[74].tilt" valueReference="918" description="fraction of the kinetic energy of mode 74 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[74].mesh_strain" valueReference="919" description="fraction of the strain energy of mode 74 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[74].bearing_strain" valueReference="920" description="fraction of the strain energy of mode 74 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[74].part" valueReference="921" description="part with the largest share of the kinetic energy of mode 74: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[75].frequency" valueReference="922" description="natural frequency 75 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[75].torsional" valueReference="923" description="fraction of the kinetic energy of mode 75 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[75].lateral" valueReference="924" description="fraction of the kinetic energy of mode 75 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[75].axial" valueReference="925" description="fraction of the kinetic energy of mode 75 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[75].tilt" valueReference="926" description="fraction of the kinetic energy of mode 75 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[75].mesh_strain" valueReference="927" description="fraction of the strain energy of mode 75 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[75].bearing_strain" valueReference="928" description="fraction of the strain energy of mode 75 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[75].part" valueReference="929" description="part with the largest share of the kinetic energy of mode 75: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="G4.base_radius" valueReference="930" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G7.base_radius" valueReference="931" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G5.base_radius" valueReference="932" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G8.base_radius" valueReference="933" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G6.base_radius" valueReference="934" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G1.base_radius" valueReference="935" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G2.base_radius" valueReference="936" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G11.base_radius" valueReference="937" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S1.base_radius" valueReference="938" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R1.base_radius" valueReference="939" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S2.base_radius" valueReference="940" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R2.base_radius" valueReference="941" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S3.base_radius" valueReference="942" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R3.base_radius" valueReference="943" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].base_radius" valueReference="944" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].base_radius" valueReference="945" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].base_radius" valueReference="946" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].base_radius" valueReference="947" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].base_radius" valueReference="948" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].base_radius" valueReference="949" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].base_radius" valueReference="950" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].base_radius" valueReference="951" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].base_radius" valueReference="952" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G47.base_helix_angle" valueReference="953" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="G47.contact_ratio" valueReference="954" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G47.transverse_contact_ratio" valueReference="955" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G47.overlap_ratio" valueReference="956" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G47.working_pressure_angle" valueReference="957" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="G58.base_helix_angle" valueReference="958" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="G58.contact_ratio" valueReference="959" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G58.transverse_contact_ratio" valueReference="960" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G58.overlap_ratio" valueReference="961" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G58.working_pressure_angle" valueReference="962" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="G61.base_helix_angle" valueReference="963" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="G61.contact_ratio" valueReference="964" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G61.transverse_contact_ratio" valueReference="965" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G61.overlap_ratio" valueReference="966" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G61.working_pressure_angle" valueReference="967" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="G211.base_helix_angle" valueReference="968" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="G211.contact_ratio" valueReference="969" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G211.transverse_contact_ratio" valueReference="970" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G211.overlap_ratio" valueReference="971" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G211.working_pressure_angle" valueReference="972" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].base_helix_angle" valueReference="973" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].contact_ratio" valueReference="974" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].transverse_contact_ratio" valueReference="975" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].overlap_ratio" valueReference="976" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].working_pressure_angle" valueReference="977" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].base_helix_angle" valueReference="978" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].contact_ratio" valueReference="979" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].transverse_contact_ratio" valueReference="980" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].overlap_ratio" valueReference="981" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].working_pressure_angle" valueReference="982" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].base_helix_angle" valueReference="983" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].contact_ratio" valueReference="984" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].transverse_contact_ratio" valueReference="985" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].overlap_ratio" valueReference="986" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].working_pressure_angle" valueReference="987" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].base_helix_angle" valueReference="988" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].contact_ratio" valueReference="989" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].transverse_contact_ratio" valueReference="990" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].overlap_ratio" valueReference="991" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].working_pressure_angle" valueReference="992" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].base_helix_angle" valueReference="993" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].contact_ratio" valueReference="994" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].transverse_contact_ratio" valueReference="995" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].overlap_ratio" valueReference="996" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].working_pressure_angle" valueReference="997" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].base_helix_angle" valueReference="998" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].contact_ratio" valueReference="999" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].transverse_contact_ratio" valueReference="1000" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].overlap_ratio" valueReference="1001" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].working_pressure_angle" valueReference="1002" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].base_helix_angle" valueReference="1003" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].contact_ratio" valueReference="1004" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].transverse_contact_ratio" valueReference="1005" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].overlap_ratio" valueReference="1006" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].working_pressure_angle" valueReference="1007" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].base_helix_angle" valueReference="1008" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].contact_ratio" valueReference="1009" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].transverse_contact_ratio" valueReference="1010" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].overlap_ratio" valueReference="1011" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].working_pressure_angle" valueReference="1012" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].base_helix_angle" valueReference="1013" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].contact_ratio" valueReference="1014" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].transverse_contact_ratio" valueReference="1015" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].overlap_ratio" valueReference="1016" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].working_pressure_angle" valueReference="1017" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].base_helix_angle" valueReference="1018" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].contact_ratio" valueReference="1019" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].transverse_contact_ratio" valueReference="1020" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].overlap_ratio" valueReference="1021" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].working_pressure_angle" valueReference="1022" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].base_helix_angle" valueReference="1023" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].contact_ratio" valueReference="1024" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].transverse_contact_ratio" valueReference="1025" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].overlap_ratio" valueReference="1026" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].working_pressure_angle" valueReference="1027" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].base_helix_angle" valueReference="1028" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].contact_ratio" valueReference="1029" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].transverse_contact_ratio" valueReference="1030" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].overlap_ratio" valueReference="1031" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].working_pressure_angle" valueReference="1032" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].base_helix_angle" valueReference="1033" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].contact_ratio" valueReference="1034" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].transverse_contact_ratio" valueReference="1035" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].overlap_ratio" valueReference="1036" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].working_pressure_angle" valueReference="1037" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].base_helix_angle" valueReference="1038" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].contact_ratio" valueReference="1039" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].transverse_contact_ratio" valueReference="1040" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].overlap_ratio" valueReference="1041" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].working_pressure_angle" valueReference="1042" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].base_helix_angle" valueReference="1043" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].contact_ratio" valueReference="1044" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].transverse_contact_ratio" valueReference="1045" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].overlap_ratio" valueReference="1046" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].working_pressure_angle" valueReference="1047" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].base_helix_angle" valueReference="1048" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].contact_ratio" valueReference="1049" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].transverse_contact_ratio" valueReference="1050" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].overlap_ratio" valueReference="1051" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].working_pressure_angle" valueReference="1052" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].base_helix_angle" valueReference="1053" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].contact_ratio" valueReference="1054" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].transverse_contact_ratio" valueReference="1055" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].overlap_ratio" valueReference="1056" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].working_pressure_angle" valueReference="1057" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].base_helix_angle" valueReference="1058" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].contact_ratio" valueReference="1059" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].transverse_contact_ratio" valueReference="1060" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].overlap_ratio" valueReference="1061" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].working_pressure_angle" valueReference="1062" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="G4.teeth" valueReference="1063" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="60"/>
    </ScalarVariable>
    <ScalarVariable name="G4.normal_module" valueReference="1064" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="2e-3"/>
    </ScalarVariable>
    <ScalarVariable name="G4.normal_pressure_angle" valueReference="1065" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="G4.helix_angle" valueReference="1066" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.4363323129985824"/>
    </ScalarVariable>
    <ScalarVariable name="G4.face_width" valueReference="1067" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="G4.profile_shift" valueReference="1068" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G4.addendum_coefficient" valueReference="1069" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G4.dedendum_coefficient" valueReference="1070" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="G4.mass" valueReference="1071" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G4.inertia" valueReference="1072" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G7.teeth" valueReference="1073" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="G7.normal_module" valueReference="1074" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="2e-3"/>
    </ScalarVariable>
    <ScalarVariable name="G7.normal_pressure_angle" valueReference="1075" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="G7.helix_angle" valueReference="1076" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.4363323129985824"/>
    </ScalarVariable>
    <ScalarVariable name="G7.face_width" valueReference="1077" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="G7.profile_shift" valueReference="1078" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G7.addendum_coefficient" valueReference="1079" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G7.dedendum_coefficient" valueReference="1080" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="G7.mass" valueReference="1081" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G7.inertia" valueReference="1082" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G5.teeth" valueReference="1083" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="G5.normal_module" valueReference="1084" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="2e-3"/>
    </ScalarVariable>
    <ScalarVariable name="G5.normal_pressure_angle" valueReference="1085" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="G5.helix_angle" valueReference="1086" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.4363323129985824"/>
    </ScalarVariable>
    <ScalarVariable name="G5.face_width" valueReference="1087" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="G5.profile_shift" valueReference="1088" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G5.addendum_coefficient" valueReference="1089" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G5.dedendum_coefficient" valueReference="1090" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="G5.mass" valueReference="1091" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G5.inertia" valueReference="1092" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G8.teeth" valueReference="1093" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="60"/>
    </ScalarVariable>
    <ScalarVariable name="G8.normal_module" valueReference="1094" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="2e-3"/>
    </ScalarVariable>
    <ScalarVariable name="G8.normal_pressure_angle" valueReference="1095" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="G8.helix_angle" valueReference="1096" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.4363323129985824"/>
    </ScalarVariable>
    <ScalarVariable name="G8.face_width" valueReference="1097" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="G8.profile_shift" valueReference="1098" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G8.addendum_coefficient" valueReference="1099" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G8.dedendum_coefficient" valueReference="1100" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="G8.mass" valueReference="1101" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G8.inertia" valueReference="1102" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G6.teeth" valueReference="1103" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="45"/>
    </ScalarVariable>
    <ScalarVariable name="G6.normal_module" valueReference="1104" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="2e-3"/>
    </ScalarVariable>
    <ScalarVariable name="G6.normal_pressure_angle" valueReference="1105" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="G6.helix_angle" valueReference="1106" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.4363323129985824"/>
    </ScalarVariable>
    <ScalarVariable name="G6.face_width" valueReference="1107" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="G6.profile_shift" valueReference="1108" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G6.addendum_coefficient" valueReference="1109" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G6.dedendum_coefficient" valueReference="1110" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="G6.mass" valueReference="1111" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G6.inertia" valueReference="1112" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G1.teeth" valueReference="1113" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="55"/>
    </ScalarVariable>
    <ScalarVariable name="G1.normal_module" valueReference="1114" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="2e-3"/>
    </ScalarVariable>
    <ScalarVariable name="G1.normal_pressure_angle" valueReference="1115" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="G1.helix_angle" valueReference="1116" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.4363323129985824"/>
    </ScalarVariable>
    <ScalarVariable name="G1.face_width" valueReference="1117" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="G1.profile_shift" valueReference="1118" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G1.addendum_coefficient" valueReference="1119" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G1.dedendum_coefficient" valueReference="1120" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="G1.mass" valueReference="1121" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G1.inertia" valueReference="1122" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G2.teeth" valueReference="1123" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="23"/>
    </ScalarVariable>
    <ScalarVariable name="G2.normal_module" valueReference="1124" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0025"/>
    </ScalarVariable>
    <ScalarVariable name="G2.normal_pressure_angle" valueReference="1125" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="G2.helix_angle" valueReference="1126" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="G2.face_width" valueReference="1127" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="G2.profile_shift" valueReference="1128" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G2.addendum_coefficient" valueReference="1129" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G2.dedendum_coefficient" valueReference="1130" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="G2.mass" valueReference="1131" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G2.inertia" valueReference="1132" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G11.teeth" valueReference="1133" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="83"/>
    </ScalarVariable>
    <ScalarVariable name="G11.normal_module" valueReference="1134" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0025"/>
    </ScalarVariable>
    <ScalarVariable name="G11.normal_pressure_angle" valueReference="1135" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="G11.helix_angle" valueReference="1136" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="G11.face_width" valueReference="1137" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="G11.profile_shift" valueReference="1138" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G11.addendum_coefficient" valueReference="1139" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G11.dedendum_coefficient" valueReference="1140" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="G11.mass" valueReference="1141" description="mass of the gear&apos;s body (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="6"/>
    </ScalarVariable>
    <ScalarVariable name="G11.inertia" valueReference="1142" description="polar moment of inertia (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="S1.teeth" valueReference="1143" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="30"/>
    </ScalarVariable>
    <ScalarVariable name="S1.normal_module" valueReference="1144" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="S1.normal_pressure_angle" valueReference="1145" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="S1.helix_angle" valueReference="1146" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="S1.face_width" valueReference="1147" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="S1.profile_shift" valueReference="1148" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="S1.addendum_coefficient" valueReference="1149" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="S1.dedendum_coefficient" valueReference="1150" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="S1.mass" valueReference="1151" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="S1.inertia" valueReference="1152" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="R1.teeth" valueReference="1153" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="66"/>
    </ScalarVariable>
    <ScalarVariable name="R1.normal_module" valueReference="1154" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="R1.normal_pressure_angle" valueReference="1155" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="R1.helix_angle" valueReference="1156" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="R1.face_width" valueReference="1157" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="R1.profile_shift" valueReference="1158" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="R1.addendum_coefficient" valueReference="1159" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="R1.dedendum_coefficient" valueReference="1160" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="R1.mass" valueReference="1161" description="mass of the gear&apos;s body (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="R1.inertia" valueReference="1162" description="polar moment of inertia (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="0.0013"/>
    </ScalarVariable>
    <ScalarVariable name="S2.teeth" valueReference="1163" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="30"/>
    </ScalarVariable>
    <ScalarVariable name="S2.normal_module" valueReference="1164" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="S2.normal_pressure_angle" valueReference="1165" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="S2.helix_angle" valueReference="1166" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="S2.face_width" valueReference="1167" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="S2.profile_shift" valueReference="1168" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="S2.addendum_coefficient" valueReference="1169" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="S2.dedendum_coefficient" valueReference="1170" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="S2.mass" valueReference="1171" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="S2.inertia" valueReference="1172" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="R2.teeth" valueReference="1173" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="66"/>
    </ScalarVariable>
    <ScalarVariable name="R2.normal_module" valueReference="1174" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="R2.normal_pressure_angle" valueReference="1175" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="R2.helix_angle" valueReference="1176" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="R2.face_width" valueReference="1177" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="R2.profile_shift" valueReference="1178" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="R2.addendum_coefficient" valueReference="1179" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="R2.dedendum_coefficient" valueReference="1180" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="R2.mass" valueReference="1181" description="mass of the gear&apos;s body (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="R2.inertia" valueReference="1182" description="polar moment of inertia (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="0.0013"/>
    </ScalarVariable>
    <ScalarVariable name="S3.teeth" valueReference="1183" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="36"/>
    </ScalarVariable>
    <ScalarVariable name="S3.normal_module" valueReference="1184" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="S3.normal_pressure_angle" valueReference="1185" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="S3.helix_angle" valueReference="1186" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="S3.face_width" valueReference="1187" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="S3.profile_shift" valueReference="1188" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="S3.addendum_coefficient" valueReference="1189" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="S3.dedendum_coefficient" valueReference="1190" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="S3.mass" valueReference="1191" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="S3.inertia" valueReference="1192" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="R3.teeth" valueReference="1193" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="72"/>
    </ScalarVariable>
    <ScalarVariable name="R3.normal_module" valueReference="1194" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="R3.normal_pressure_angle" valueReference="1195" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="R3.helix_angle" valueReference="1196" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="R3.face_width" valueReference="1197" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="R3.profile_shift" valueReference="1198" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="R3.addendum_coefficient" valueReference="1199" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="R3.dedendum_coefficient" valueReference="1200" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="R3.mass" valueReference="1201" description="mass of the gear&apos;s body (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="0.44"/>
    </ScalarVariable>
    <ScalarVariable name="R3.inertia" valueReference="1202" description="polar moment of inertia (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="0.00166"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].teeth" valueReference="1203" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="18"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].normal_module" valueReference="1204" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].normal_pressure_angle" valueReference="1205" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].helix_angle" valueReference="1206" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].face_width" valueReference="1207" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].profile_shift" valueReference="1208" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].addendum_coefficient" valueReference="1209" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].dedendum_coefficient" valueReference="1210" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].mass" valueReference="1211" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].inertia" valueReference="1212" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].teeth" valueReference="1213" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="18"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].normal_module" valueReference="1214" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].normal_pressure_angle" valueReference="1215" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].helix_angle" valueReference="1216" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].face_width" valueReference="1217" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].profile_shift" valueReference="1218" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].addendum_coefficient" valueReference="1219" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].dedendum_coefficient" valueReference="1220" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].mass" valueReference="1221" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].inertia" valueReference="1222" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].teeth" valueReference="1223" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="18"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].normal_module" valueReference="1224" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].normal_pressure_angle" valueReference="1225" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].helix_angle" valueReference="1226" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].face_width" valueReference="1227" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].profile_shift" valueReference="1228" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].addendum_coefficient" valueReference="1229" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].dedendum_coefficient" valueReference="1230" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].mass" valueReference="1231" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].inertia" valueReference="1232" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].teeth" valueReference="1233" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="18"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].normal_module" valueReference="1234" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].normal_pressure_angle" valueReference="1235" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].helix_angle" valueReference="1236" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].face_width" valueReference="1237" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].profile_shift" valueReference="1238" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].addendum_coefficient" valueReference="1239" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].dedendum_coefficient" valueReference="1240" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].mass" valueReference="1241" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].inertia" valueReference="1242" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].teeth" valueReference="1243" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="18"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].normal_module" valueReference="1244" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].normal_pressure_angle" valueReference="1245" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].helix_angle" valueReference="1246" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].face_width" valueReference="1247" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].profile_shift" valueReference="1248" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].addendum_coefficient" valueReference="1249" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].dedendum_coefficient" valueReference="1250" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].mass" valueReference="1251" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].inertia" valueReference="1252" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].teeth" valueReference="1253" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="18"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].normal_module" valueReference="1254" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].normal_pressure_angle" valueReference="1255" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].helix_angle" valueReference="1256" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].face_width" valueReference="1257" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].profile_shift" valueReference="1258" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].addendum_coefficient" valueReference="1259" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].dedendum_coefficient" valueReference="1260" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].mass" valueReference="1261" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].inertia" valueReference="1262" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].teeth" valueReference="1263" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="18"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].normal_module" valueReference="1264" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].normal_pressure_angle" valueReference="1265" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].helix_angle" valueReference="1266" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].face_width" valueReference="1267" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].profile_shift" valueReference="1268" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].addendum_coefficient" valueReference="1269" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].dedendum_coefficient" valueReference="1270" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].mass" valueReference="1271" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].inertia" valueReference="1272" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].teeth" valueReference="1273" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="18"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].normal_module" valueReference="1274" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].normal_pressure_angle" valueReference="1275" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].helix_angle" valueReference="1276" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].face_width" valueReference="1277" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].profile_shift" valueReference="1278" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].addendum_coefficient" valueReference="1279" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].dedendum_coefficient" valueReference="1280" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].mass" valueReference="1281" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].inertia" valueReference="1282" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].teeth" valueReference="1283" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="18"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].normal_module" valueReference="1284" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].normal_pressure_angle" valueReference="1285" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].helix_angle" valueReference="1286" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].face_width" valueReference="1287" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].profile_shift" valueReference="1288" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].addendum_coefficient" valueReference="1289" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].dedendum_coefficient" valueReference="1290" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].mass" valueReference="1291" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].inertia" valueReference="1292" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G5_bearing.kx" valueReference="1293" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="G5_bearing.ky" valueReference="1294" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="G5_bearing.kz" valueReference="1295" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="G5_bearing.damping_ratio" valueReference="1296" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="G6_bearing.kx" valueReference="1297" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="G6_bearing.ky" valueReference="1298" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="G6_bearing.kz" valueReference="1299" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="G6_bearing.damping_ratio" valueReference="1300" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="G1_bearing.kx" valueReference="1301" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="G1_bearing.ky" valueReference="1302" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="G1_bearing.kz" valueReference="1303" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="G1_bearing.damping_ratio" valueReference="1304" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="G2_bearing.kx" valueReference="1305" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="G2_bearing.ky" valueReference="1306" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="G2_bearing.kz" valueReference="1307" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="G2_bearing.damping_ratio" valueReference="1308" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="G11_bearing.kx" valueReference="1309" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="G11_bearing.ky" valueReference="1310" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="G11_bearing.kz" valueReference="1311" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="G11_bearing.damping_ratio" valueReference="1312" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="R1_G4_bearing.kz" valueReference="1313" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="R1_G4_bearing.damping_ratio" valueReference="1314" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="S2_G7_bearing.kz" valueReference="1315" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="S2_G7_bearing.damping_ratio" valueReference="1316" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="R2_G8_bearing.kz" valueReference="1317" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="R2_G8_bearing.damping_ratio" valueReference="1318" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="S1_bearing.kz" valueReference="1319" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="S1_bearing.damping_ratio" valueReference="1320" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="S3_bearing.kz" valueReference="1321" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="S3_bearing.damping_ratio" valueReference="1322" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="R3_bearing.kz" valueReference="1323" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="R3_bearing.damping_ratio" valueReference="1324" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="R1_G4_web.k" valueReference="1325" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="5e6"/>
    </ScalarVariable>
    <ScalarVariable name="R1_G4_web.damping_ratio" valueReference="1326" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="S2_G7_web.k" valueReference="1327" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="5e6"/>
    </ScalarVariable>
    <ScalarVariable name="S2_G7_web.damping_ratio" valueReference="1328" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="R2_G8_web.k" valueReference="1329" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="5e6"/>
    </ScalarVariable>
    <ScalarVariable name="R2_G8_web.damping_ratio" valueReference="1330" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="G1_S3_spline.k" valueReference="1331" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="2e6"/>
    </ScalarVariable>
    <ScalarVariable name="G1_S3_spline.damping_ratio" valueReference="1332" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="H2_R3.k" valueReference="1333" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="2e6"/>
    </ScalarVariable>
    <ScalarVariable name="H2_R3.damping_ratio" valueReference="1334" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="H3_G2.k" valueReference="1335" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="H3_G2.damping_ratio" valueReference="1336" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="C2.k" valueReference="1337" description="torsional stiffness of the closed clutch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="3e5"/>
    </ScalarVariable>
    <ScalarVariable name="C2.damping_ratio" valueReference="1338" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="C3.k" valueReference="1339" description="torsional stiffness of the closed clutch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="3e5"/>
    </ScalarVariable>
    <ScalarVariable name="C3.damping_ratio" valueReference="1340" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="C4.k" valueReference="1341" description="torsional stiffness of the closed clutch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="3e5"/>
    </ScalarVariable>
    <ScalarVariable name="C4.damping_ratio" valueReference="1342" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="C1.k" valueReference="1343" description="torsional stiffness of the closed clutch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="3e5"/>
    </ScalarVariable>
    <ScalarVariable name="C1.damping_ratio" valueReference="1344" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="B1.k" valueReference="1345" description="torsional stiffness of the closed brake" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="B1.damping_ratio" valueReference="1346" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="P1.pin_k" valueReference="1347" description="radial and tangential stiffness of each planet pin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="P1.pin_kz" valueReference="1348" description="axial stiffness of each planet pin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="1e8"/>
    </ScalarVariable>
    <ScalarVariable name="P1.pin_damping_ratio" valueReference="1349" description="damping ratio of the pin springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="H1.mass" valueReference="1350" description="mass of the carrier" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="H1.inertia" valueReference="1351" description="polar moment of inertia of the carrier" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="2e-3"/>
    </ScalarVariable>
    <ScalarVariable name="P2.pin_k" valueReference="1352" description="radial and tangential stiffness of each planet pin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="P2.pin_kz" valueReference="1353" description="axial stiffness of each planet pin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="1e8"/>
    </ScalarVariable>
    <ScalarVariable name="P2.pin_damping_ratio" valueReference="1354" description="damping ratio of the pin springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="H2.mass" valueReference="1355" description="mass of the carrier" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="H2.inertia" valueReference="1356" description="polar moment of inertia of the carrier" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="2e-3"/>
    </ScalarVariable>
    <ScalarVariable name="P3.pin_k" valueReference="1357" description="radial and tangential stiffness of each planet pin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="P3.pin_kz" valueReference="1358" description="axial stiffness of each planet pin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="1e8"/>
    </ScalarVariable>
    <ScalarVariable name="P3.pin_damping_ratio" valueReference="1359" description="damping ratio of the pin springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="H3.mass" valueReference="1360" description="mass of the carrier" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="1.1"/>
    </ScalarVariable>
    <ScalarVariable name="H3.inertia" valueReference="1361" description="polar moment of inertia of the carrier" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="0.0025"/>
    </ScalarVariable>
    <ScalarVariable name="G47.installation_angle" valueReference="1362" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G47.center_distance" valueReference="1363" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G47.k_mean" valueReference="1364" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="G47.k_scale" valueReference="1365" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G47.ripple_scale" valueReference="1366" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G47.te_scale" valueReference="1367" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G47.te_amplitude" valueReference="1368" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G47.te_phase" valueReference="1369" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G47.ste_mean" valueReference="1370" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G47.damping_ratio" valueReference="1371" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="G47.backlash" valueReference="1372" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G47.phase" valueReference="1373" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G58.installation_angle" valueReference="1374" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G58.center_distance" valueReference="1375" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G58.k_mean" valueReference="1376" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="G58.k_scale" valueReference="1377" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G58.ripple_scale" valueReference="1378" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G58.te_scale" valueReference="1379" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G58.te_amplitude" valueReference="1380" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G58.te_phase" valueReference="1381" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G58.ste_mean" valueReference="1382" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G58.damping_ratio" valueReference="1383" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="G58.backlash" valueReference="1384" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G58.phase" valueReference="1385" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G61.installation_angle" valueReference="1386" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G61.center_distance" valueReference="1387" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G61.k_mean" valueReference="1388" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="G61.k_scale" valueReference="1389" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G61.ripple_scale" valueReference="1390" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G61.te_scale" valueReference="1391" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G61.te_amplitude" valueReference="1392" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G61.te_phase" valueReference="1393" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G61.ste_mean" valueReference="1394" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G61.damping_ratio" valueReference="1395" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="G61.backlash" valueReference="1396" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G61.phase" valueReference="1397" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G211.installation_angle" valueReference="1398" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="5.235987755982989"/>
    </ScalarVariable>
    <ScalarVariable name="G211.center_distance" valueReference="1399" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G211.k_mean" valueReference="1400" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="G211.k_scale" valueReference="1401" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G211.ripple_scale" valueReference="1402" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G211.te_scale" valueReference="1403" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G211.te_amplitude" valueReference="1404" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G211.te_phase" valueReference="1405" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G211.ste_mean" valueReference="1406" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G211.damping_ratio" valueReference="1407" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="G211.backlash" valueReference="1408" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G211.phase" valueReference="1409" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].installation_angle" valueReference="1410" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].center_distance" valueReference="1411" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].k_mean" valueReference="1412" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].k_scale" valueReference="1413" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].ripple_scale" valueReference="1414" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].te_scale" valueReference="1415" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].te_amplitude" valueReference="1416" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].te_phase" valueReference="1417" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].ste_mean" valueReference="1418" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].damping_ratio" valueReference="1419" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].backlash" valueReference="1420" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].phase" valueReference="1421" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].installation_angle" valueReference="1422" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].center_distance" valueReference="1423" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].k_mean" valueReference="1424" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].k_scale" valueReference="1425" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].ripple_scale" valueReference="1426" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].te_scale" valueReference="1427" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].te_amplitude" valueReference="1428" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].te_phase" valueReference="1429" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].ste_mean" valueReference="1430" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].damping_ratio" valueReference="1431" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].backlash" valueReference="1432" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].phase" valueReference="1433" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].installation_angle" valueReference="1434" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].center_distance" valueReference="1435" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].k_mean" valueReference="1436" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].k_scale" valueReference="1437" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].ripple_scale" valueReference="1438" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].te_scale" valueReference="1439" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].te_amplitude" valueReference="1440" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].te_phase" valueReference="1441" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].ste_mean" valueReference="1442" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].damping_ratio" valueReference="1443" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].backlash" valueReference="1444" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].phase" valueReference="1445" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].installation_angle" valueReference="1446" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].center_distance" valueReference="1447" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].k_mean" valueReference="1448" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].k_scale" valueReference="1449" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].ripple_scale" valueReference="1450" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].te_scale" valueReference="1451" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].te_amplitude" valueReference="1452" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].te_phase" valueReference="1453" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].ste_mean" valueReference="1454" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].damping_ratio" valueReference="1455" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].backlash" valueReference="1456" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].phase" valueReference="1457" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].installation_angle" valueReference="1458" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].center_distance" valueReference="1459" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].k_mean" valueReference="1460" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].k_scale" valueReference="1461" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].ripple_scale" valueReference="1462" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].te_scale" valueReference="1463" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].te_amplitude" valueReference="1464" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].te_phase" valueReference="1465" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].ste_mean" valueReference="1466" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].damping_ratio" valueReference="1467" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].backlash" valueReference="1468" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].phase" valueReference="1469" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].installation_angle" valueReference="1470" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].center_distance" valueReference="1471" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].k_mean" valueReference="1472" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].k_scale" valueReference="1473" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].ripple_scale" valueReference="1474" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].te_scale" valueReference="1475" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].te_amplitude" valueReference="1476" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].te_phase" valueReference="1477" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].ste_mean" valueReference="1478" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].damping_ratio" valueReference="1479" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].backlash" valueReference="1480" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].phase" valueReference="1481" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].installation_angle" valueReference="1482" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].center_distance" valueReference="1483" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].k_mean" valueReference="1484" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].k_scale" valueReference="1485" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].ripple_scale" valueReference="1486" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].te_scale" valueReference="1487" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].te_amplitude" valueReference="1488" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].te_phase" valueReference="1489" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].ste_mean" valueReference="1490" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].damping_ratio" valueReference="1491" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].backlash" valueReference="1492" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].phase" valueReference="1493" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].installation_angle" valueReference="1494" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].center_distance" valueReference="1495" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].k_mean" valueReference="1496" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].k_scale" valueReference="1497" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].ripple_scale" valueReference="1498" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].te_scale" valueReference="1499" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].te_amplitude" valueReference="1500" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].te_phase" valueReference="1501" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].ste_mean" valueReference="1502" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].damping_ratio" valueReference="1503" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].backlash" valueReference="1504" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].phase" valueReference="1505" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].installation_angle" valueReference="1506" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].center_distance" valueReference="1507" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].k_mean" valueReference="1508" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].k_scale" valueReference="1509" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].ripple_scale" valueReference="1510" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].te_scale" valueReference="1511" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].te_amplitude" valueReference="1512" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].te_phase" valueReference="1513" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].ste_mean" valueReference="1514" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].damping_ratio" valueReference="1515" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].backlash" valueReference="1516" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].phase" valueReference="1517" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].installation_angle" valueReference="1518" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].center_distance" valueReference="1519" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].k_mean" valueReference="1520" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].k_scale" valueReference="1521" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].ripple_scale" valueReference="1522" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].te_scale" valueReference="1523" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].te_amplitude" valueReference="1524" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].te_phase" valueReference="1525" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].ste_mean" valueReference="1526" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].damping_ratio" valueReference="1527" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].backlash" valueReference="1528" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].phase" valueReference="1529" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].installation_angle" valueReference="1530" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].center_distance" valueReference="1531" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].k_mean" valueReference="1532" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].k_scale" valueReference="1533" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].ripple_scale" valueReference="1534" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].te_scale" valueReference="1535" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].te_amplitude" valueReference="1536" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].te_phase" valueReference="1537" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].ste_mean" valueReference="1538" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].damping_ratio" valueReference="1539" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].backlash" valueReference="1540" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].phase" valueReference="1541" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].installation_angle" valueReference="1542" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].center_distance" valueReference="1543" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].k_mean" valueReference="1544" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].k_scale" valueReference="1545" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].ripple_scale" valueReference="1546" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].te_scale" valueReference="1547" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].te_amplitude" valueReference="1548" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].te_phase" valueReference="1549" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].ste_mean" valueReference="1550" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].damping_ratio" valueReference="1551" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].backlash" valueReference="1552" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].phase" valueReference="1553" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].installation_angle" valueReference="1554" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].center_distance" valueReference="1555" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].k_mean" valueReference="1556" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].k_scale" valueReference="1557" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].ripple_scale" valueReference="1558" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].te_scale" valueReference="1559" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].te_amplitude" valueReference="1560" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].te_phase" valueReference="1561" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].ste_mean" valueReference="1562" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].damping_ratio" valueReference="1563" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].backlash" valueReference="1564" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].phase" valueReference="1565" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].installation_angle" valueReference="1566" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].center_distance" valueReference="1567" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].k_mean" valueReference="1568" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].k_scale" valueReference="1569" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].ripple_scale" valueReference="1570" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].te_scale" valueReference="1571" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].te_amplitude" valueReference="1572" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].te_phase" valueReference="1573" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].ste_mean" valueReference="1574" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].damping_ratio" valueReference="1575" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].backlash" valueReference="1576" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].phase" valueReference="1577" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].installation_angle" valueReference="1578" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].center_distance" valueReference="1579" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].k_mean" valueReference="1580" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].k_scale" valueReference="1581" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].ripple_scale" valueReference="1582" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].te_scale" valueReference="1583" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].te_amplitude" valueReference="1584" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].te_phase" valueReference="1585" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].ste_mean" valueReference="1586" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].damping_ratio" valueReference="1587" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].backlash" valueReference="1588" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].phase" valueReference="1589" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].installation_angle" valueReference="1590" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].center_distance" valueReference="1591" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].k_mean" valueReference="1592" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].k_scale" valueReference="1593" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].ripple_scale" valueReference="1594" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].te_scale" valueReference="1595" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].te_amplitude" valueReference="1596" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].te_phase" valueReference="1597" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].ste_mean" valueReference="1598" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].damping_ratio" valueReference="1599" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].backlash" valueReference="1600" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].phase" valueReference="1601" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].installation_angle" valueReference="1602" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].center_distance" valueReference="1603" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].k_mean" valueReference="1604" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].k_scale" valueReference="1605" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].ripple_scale" valueReference="1606" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].te_scale" valueReference="1607" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].te_amplitude" valueReference="1608" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].te_phase" valueReference="1609" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].ste_mean" valueReference="1610" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].damping_ratio" valueReference="1611" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].backlash" valueReference="1612" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].phase" valueReference="1613" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].installation_angle" valueReference="1614" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].center_distance" valueReference="1615" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].k_mean" valueReference="1616" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].k_scale" valueReference="1617" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].ripple_scale" valueReference="1618" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].te_scale" valueReference="1619" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].te_amplitude" valueReference="1620" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].te_phase" valueReference="1621" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].ste_mean" valueReference="1622" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].damping_ratio" valueReference="1623" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].backlash" valueReference="1624" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].phase" valueReference="1625" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="engine.shaft_k" valueReference="1626" description="torsional stiffness of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="engine.shaft_damping_ratio" valueReference="1627" description="damping ratio of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="wheels.inertia" valueReference="1628" description="inertia of the port node" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="50"/>
    </ScalarVariable>
    <ScalarVariable name="wheels.shaft_k" valueReference="1629" description="torsional stiffness of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="2e4"/>
    </ScalarVariable>
    <ScalarVariable name="wheels.shaft_damping_ratio" valueReference="1630" description="damping ratio of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="solver.tolerance" valueReference="1631" description="relative tolerance of the error-controlled integrator" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-14" max="0.01" start="2e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method" valueReference="1632" description="integration method: 1 Dormand-Prince 5(4) (explicit, the default), 2 TR-BDF2 (implicit, L-stable: for very stiff bearings)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="engine.reaction_torque" valueReference="1633" description="torque the train applies through port engine to what drives it, -engine.torque: the torque input of a torque-driven port of another FMU connected to this one (the OSP port group of engine)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="3" dependencies="" dependenciesKind=""/>
      <Unknown index="5" dependencies="" dependenciesKind=""/>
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
      <Unknown index="1634" dependencies="1" dependenciesKind="dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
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
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
      <Unknown index="543"/>
      <Unknown index="544"/>
      <Unknown index="545"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="615"/>
      <Unknown index="616"/>
      <Unknown index="617"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="620"/>
      <Unknown index="621"/>
      <Unknown index="622"/>
      <Unknown index="623"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="627"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
      <Unknown index="639"/>
      <Unknown index="640"/>
      <Unknown index="641"/>
      <Unknown index="642"/>
      <Unknown index="643"/>
      <Unknown index="644"/>
      <Unknown index="645"/>
      <Unknown index="646"/>
      <Unknown index="647"/>
      <Unknown index="648"/>
      <Unknown index="649"/>
      <Unknown index="650"/>
      <Unknown index="651"/>
      <Unknown index="652"/>
      <Unknown index="653"/>
      <Unknown index="654"/>
      <Unknown index="655"/>
      <Unknown index="656"/>
      <Unknown index="657"/>
      <Unknown index="658"/>
      <Unknown index="659"/>
      <Unknown index="660"/>
      <Unknown index="661"/>
      <Unknown index="662"/>
      <Unknown index="663"/>
      <Unknown index="664"/>
      <Unknown index="665"/>
      <Unknown index="666"/>
      <Unknown index="667"/>
      <Unknown index="668"/>
      <Unknown index="669"/>
      <Unknown index="670"/>
      <Unknown index="671"/>
      <Unknown index="672"/>
      <Unknown index="673"/>
      <Unknown index="674"/>
      <Unknown index="675"/>
      <Unknown index="676"/>
      <Unknown index="677"/>
      <Unknown index="678"/>
      <Unknown index="679"/>
      <Unknown index="680"/>
      <Unknown index="681"/>
      <Unknown index="682"/>
      <Unknown index="683"/>
      <Unknown index="684"/>
      <Unknown index="685"/>
      <Unknown index="686"/>
      <Unknown index="687"/>
      <Unknown index="688"/>
      <Unknown index="689"/>
      <Unknown index="690"/>
      <Unknown index="691"/>
      <Unknown index="692"/>
      <Unknown index="693"/>
      <Unknown index="694"/>
      <Unknown index="695"/>
      <Unknown index="696"/>
      <Unknown index="697"/>
      <Unknown index="698"/>
      <Unknown index="699"/>
      <Unknown index="700"/>
      <Unknown index="701"/>
      <Unknown index="702"/>
      <Unknown index="703"/>
      <Unknown index="704"/>
      <Unknown index="705"/>
      <Unknown index="706"/>
      <Unknown index="707"/>
      <Unknown index="708"/>
      <Unknown index="709"/>
      <Unknown index="710"/>
      <Unknown index="711"/>
      <Unknown index="712"/>
      <Unknown index="713"/>
      <Unknown index="714"/>
      <Unknown index="715"/>
      <Unknown index="716"/>
      <Unknown index="717"/>
      <Unknown index="718"/>
      <Unknown index="719"/>
      <Unknown index="720"/>
      <Unknown index="721"/>
      <Unknown index="722"/>
      <Unknown index="723"/>
      <Unknown index="724"/>
      <Unknown index="725"/>
      <Unknown index="726"/>
      <Unknown index="727"/>
      <Unknown index="728"/>
      <Unknown index="729"/>
      <Unknown index="730"/>
      <Unknown index="731"/>
      <Unknown index="732"/>
      <Unknown index="733"/>
      <Unknown index="734"/>
      <Unknown index="735"/>
      <Unknown index="736"/>
      <Unknown index="737"/>
      <Unknown index="738"/>
      <Unknown index="739"/>
      <Unknown index="740"/>
      <Unknown index="741"/>
      <Unknown index="742"/>
      <Unknown index="743"/>
      <Unknown index="744"/>
      <Unknown index="745"/>
      <Unknown index="746"/>
      <Unknown index="747"/>
      <Unknown index="748"/>
      <Unknown index="749"/>
      <Unknown index="750"/>
      <Unknown index="751"/>
      <Unknown index="752"/>
      <Unknown index="753"/>
      <Unknown index="754"/>
      <Unknown index="755"/>
      <Unknown index="756"/>
      <Unknown index="757"/>
      <Unknown index="758"/>
      <Unknown index="759"/>
      <Unknown index="760"/>
      <Unknown index="761"/>
      <Unknown index="762"/>
      <Unknown index="763"/>
      <Unknown index="764"/>
      <Unknown index="765"/>
      <Unknown index="766"/>
      <Unknown index="767"/>
      <Unknown index="768"/>
      <Unknown index="769"/>
      <Unknown index="770"/>
      <Unknown index="771"/>
      <Unknown index="772"/>
      <Unknown index="773"/>
      <Unknown index="774"/>
      <Unknown index="775"/>
      <Unknown index="776"/>
      <Unknown index="777"/>
      <Unknown index="778"/>
      <Unknown index="779"/>
      <Unknown index="780"/>
      <Unknown index="781"/>
      <Unknown index="782"/>
      <Unknown index="783"/>
      <Unknown index="784"/>
      <Unknown index="785"/>
      <Unknown index="786"/>
      <Unknown index="787"/>
      <Unknown index="788"/>
      <Unknown index="789"/>
      <Unknown index="790"/>
      <Unknown index="791"/>
      <Unknown index="792"/>
      <Unknown index="793"/>
      <Unknown index="794"/>
      <Unknown index="795"/>
      <Unknown index="796"/>
      <Unknown index="797"/>
      <Unknown index="798"/>
      <Unknown index="799"/>
      <Unknown index="800"/>
      <Unknown index="801"/>
      <Unknown index="802"/>
      <Unknown index="803"/>
      <Unknown index="804"/>
      <Unknown index="805"/>
      <Unknown index="806"/>
      <Unknown index="807"/>
      <Unknown index="808"/>
      <Unknown index="809"/>
      <Unknown index="810"/>
      <Unknown index="811"/>
      <Unknown index="812"/>
      <Unknown index="813"/>
      <Unknown index="814"/>
      <Unknown index="815"/>
      <Unknown index="816"/>
      <Unknown index="817"/>
      <Unknown index="818"/>
      <Unknown index="819"/>
      <Unknown index="820"/>
      <Unknown index="821"/>
      <Unknown index="822"/>
      <Unknown index="823"/>
      <Unknown index="824"/>
      <Unknown index="825"/>
      <Unknown index="826"/>
      <Unknown index="827"/>
      <Unknown index="828"/>
      <Unknown index="829"/>
      <Unknown index="830"/>
      <Unknown index="831"/>
      <Unknown index="832"/>
      <Unknown index="833"/>
      <Unknown index="834"/>
      <Unknown index="835"/>
      <Unknown index="836"/>
      <Unknown index="837"/>
      <Unknown index="838"/>
      <Unknown index="839"/>
      <Unknown index="840"/>
      <Unknown index="841"/>
      <Unknown index="842"/>
      <Unknown index="843"/>
      <Unknown index="844"/>
      <Unknown index="845"/>
      <Unknown index="846"/>
      <Unknown index="847"/>
      <Unknown index="848"/>
      <Unknown index="849"/>
      <Unknown index="850"/>
      <Unknown index="851"/>
      <Unknown index="852"/>
      <Unknown index="853"/>
      <Unknown index="854"/>
      <Unknown index="855"/>
      <Unknown index="856"/>
      <Unknown index="857"/>
      <Unknown index="858"/>
      <Unknown index="859"/>
      <Unknown index="860"/>
      <Unknown index="861"/>
      <Unknown index="862"/>
      <Unknown index="863"/>
      <Unknown index="864"/>
      <Unknown index="865"/>
      <Unknown index="866"/>
      <Unknown index="867"/>
      <Unknown index="868"/>
      <Unknown index="869"/>
      <Unknown index="870"/>
      <Unknown index="871"/>
      <Unknown index="872"/>
      <Unknown index="873"/>
      <Unknown index="874"/>
      <Unknown index="875"/>
      <Unknown index="876"/>
      <Unknown index="877"/>
      <Unknown index="878"/>
      <Unknown index="879"/>
      <Unknown index="880"/>
      <Unknown index="881"/>
      <Unknown index="882"/>
      <Unknown index="883"/>
      <Unknown index="884"/>
      <Unknown index="885"/>
      <Unknown index="886"/>
      <Unknown index="887"/>
      <Unknown index="888"/>
      <Unknown index="889"/>
      <Unknown index="890"/>
      <Unknown index="891"/>
      <Unknown index="892"/>
      <Unknown index="893"/>
      <Unknown index="894"/>
      <Unknown index="895"/>
      <Unknown index="896"/>
      <Unknown index="897"/>
      <Unknown index="898"/>
      <Unknown index="899"/>
      <Unknown index="900"/>
      <Unknown index="901"/>
      <Unknown index="902"/>
      <Unknown index="903"/>
      <Unknown index="904"/>
      <Unknown index="905"/>
      <Unknown index="906"/>
      <Unknown index="907"/>
      <Unknown index="908"/>
      <Unknown index="909"/>
      <Unknown index="910"/>
      <Unknown index="911"/>
      <Unknown index="912"/>
      <Unknown index="913"/>
      <Unknown index="914"/>
      <Unknown index="915"/>
      <Unknown index="916"/>
      <Unknown index="917"/>
      <Unknown index="918"/>
      <Unknown index="919"/>
      <Unknown index="920"/>
      <Unknown index="921"/>
      <Unknown index="922"/>
      <Unknown index="923"/>
      <Unknown index="924"/>
      <Unknown index="925"/>
      <Unknown index="926"/>
      <Unknown index="927"/>
      <Unknown index="928"/>
      <Unknown index="929"/>
      <Unknown index="930"/>
      <Unknown index="931"/>
      <Unknown index="932"/>
      <Unknown index="933"/>
      <Unknown index="934"/>
      <Unknown index="935"/>
      <Unknown index="936"/>
      <Unknown index="937"/>
      <Unknown index="938"/>
      <Unknown index="939"/>
      <Unknown index="940"/>
      <Unknown index="941"/>
      <Unknown index="942"/>
      <Unknown index="943"/>
      <Unknown index="944"/>
      <Unknown index="945"/>
      <Unknown index="946"/>
      <Unknown index="947"/>
      <Unknown index="948"/>
      <Unknown index="949"/>
      <Unknown index="950"/>
      <Unknown index="951"/>
      <Unknown index="952"/>
      <Unknown index="953"/>
      <Unknown index="954"/>
      <Unknown index="955"/>
      <Unknown index="956"/>
      <Unknown index="957"/>
      <Unknown index="958"/>
      <Unknown index="959"/>
      <Unknown index="960"/>
      <Unknown index="961"/>
      <Unknown index="962"/>
      <Unknown index="963"/>
      <Unknown index="964"/>
      <Unknown index="965"/>
      <Unknown index="966"/>
      <Unknown index="967"/>
      <Unknown index="968"/>
      <Unknown index="969"/>
      <Unknown index="970"/>
      <Unknown index="971"/>
      <Unknown index="972"/>
      <Unknown index="973"/>
      <Unknown index="974"/>
      <Unknown index="975"/>
      <Unknown index="976"/>
      <Unknown index="977"/>
      <Unknown index="978"/>
      <Unknown index="979"/>
      <Unknown index="980"/>
      <Unknown index="981"/>
      <Unknown index="982"/>
      <Unknown index="983"/>
      <Unknown index="984"/>
      <Unknown index="985"/>
      <Unknown index="986"/>
      <Unknown index="987"/>
      <Unknown index="988"/>
      <Unknown index="989"/>
      <Unknown index="990"/>
      <Unknown index="991"/>
      <Unknown index="992"/>
      <Unknown index="993"/>
      <Unknown index="994"/>
      <Unknown index="995"/>
      <Unknown index="996"/>
      <Unknown index="997"/>
      <Unknown index="998"/>
      <Unknown index="999"/>
      <Unknown index="1000"/>
      <Unknown index="1001"/>
      <Unknown index="1002"/>
      <Unknown index="1003"/>
      <Unknown index="1004"/>
      <Unknown index="1005"/>
      <Unknown index="1006"/>
      <Unknown index="1007"/>
      <Unknown index="1008"/>
      <Unknown index="1009"/>
      <Unknown index="1010"/>
      <Unknown index="1011"/>
      <Unknown index="1012"/>
      <Unknown index="1013"/>
      <Unknown index="1014"/>
      <Unknown index="1015"/>
      <Unknown index="1016"/>
      <Unknown index="1017"/>
      <Unknown index="1018"/>
      <Unknown index="1019"/>
      <Unknown index="1020"/>
      <Unknown index="1021"/>
      <Unknown index="1022"/>
      <Unknown index="1023"/>
      <Unknown index="1024"/>
      <Unknown index="1025"/>
      <Unknown index="1026"/>
      <Unknown index="1027"/>
      <Unknown index="1028"/>
      <Unknown index="1029"/>
      <Unknown index="1030"/>
      <Unknown index="1031"/>
      <Unknown index="1032"/>
      <Unknown index="1033"/>
      <Unknown index="1034"/>
      <Unknown index="1035"/>
      <Unknown index="1036"/>
      <Unknown index="1037"/>
      <Unknown index="1038"/>
      <Unknown index="1039"/>
      <Unknown index="1040"/>
      <Unknown index="1041"/>
      <Unknown index="1042"/>
      <Unknown index="1043"/>
      <Unknown index="1044"/>
      <Unknown index="1045"/>
      <Unknown index="1046"/>
      <Unknown index="1047"/>
      <Unknown index="1048"/>
      <Unknown index="1049"/>
      <Unknown index="1050"/>
      <Unknown index="1051"/>
      <Unknown index="1052"/>
      <Unknown index="1053"/>
      <Unknown index="1054"/>
      <Unknown index="1055"/>
      <Unknown index="1056"/>
      <Unknown index="1057"/>
      <Unknown index="1058"/>
      <Unknown index="1059"/>
      <Unknown index="1060"/>
      <Unknown index="1061"/>
      <Unknown index="1062"/>
      <Unknown index="1063"/>
      <Unknown index="1072"/>
      <Unknown index="1073"/>
      <Unknown index="1082"/>
      <Unknown index="1083"/>
      <Unknown index="1092"/>
      <Unknown index="1093"/>
      <Unknown index="1102"/>
      <Unknown index="1103"/>
      <Unknown index="1112"/>
      <Unknown index="1113"/>
      <Unknown index="1122"/>
      <Unknown index="1123"/>
      <Unknown index="1132"/>
      <Unknown index="1133"/>
      <Unknown index="1152"/>
      <Unknown index="1153"/>
      <Unknown index="1172"/>
      <Unknown index="1173"/>
      <Unknown index="1192"/>
      <Unknown index="1193"/>
      <Unknown index="1212"/>
      <Unknown index="1213"/>
      <Unknown index="1222"/>
      <Unknown index="1223"/>
      <Unknown index="1232"/>
      <Unknown index="1233"/>
      <Unknown index="1242"/>
      <Unknown index="1243"/>
      <Unknown index="1252"/>
      <Unknown index="1253"/>
      <Unknown index="1262"/>
      <Unknown index="1263"/>
      <Unknown index="1272"/>
      <Unknown index="1273"/>
      <Unknown index="1282"/>
      <Unknown index="1283"/>
      <Unknown index="1292"/>
      <Unknown index="1293"/>
      <Unknown index="1364"/>
      <Unknown index="1365"/>
      <Unknown index="1376"/>
      <Unknown index="1377"/>
      <Unknown index="1388"/>
      <Unknown index="1389"/>
      <Unknown index="1400"/>
      <Unknown index="1401"/>
      <Unknown index="1411"/>
      <Unknown index="1412"/>
      <Unknown index="1413"/>
      <Unknown index="1423"/>
      <Unknown index="1424"/>
      <Unknown index="1425"/>
      <Unknown index="1435"/>
      <Unknown index="1436"/>
      <Unknown index="1437"/>
      <Unknown index="1447"/>
      <Unknown index="1448"/>
      <Unknown index="1449"/>
      <Unknown index="1459"/>
      <Unknown index="1460"/>
      <Unknown index="1461"/>
      <Unknown index="1471"/>
      <Unknown index="1472"/>
      <Unknown index="1473"/>
      <Unknown index="1483"/>
      <Unknown index="1484"/>
      <Unknown index="1485"/>
      <Unknown index="1495"/>
      <Unknown index="1496"/>
      <Unknown index="1497"/>
      <Unknown index="1507"/>
      <Unknown index="1508"/>
      <Unknown index="1509"/>
      <Unknown index="1519"/>
      <Unknown index="1520"/>
      <Unknown index="1521"/>
      <Unknown index="1531"/>
      <Unknown index="1532"/>
      <Unknown index="1533"/>
      <Unknown index="1543"/>
      <Unknown index="1544"/>
      <Unknown index="1545"/>
      <Unknown index="1555"/>
      <Unknown index="1556"/>
      <Unknown index="1557"/>
      <Unknown index="1567"/>
      <Unknown index="1568"/>
      <Unknown index="1569"/>
      <Unknown index="1579"/>
      <Unknown index="1580"/>
      <Unknown index="1581"/>
      <Unknown index="1591"/>
      <Unknown index="1592"/>
      <Unknown index="1593"/>
      <Unknown index="1603"/>
      <Unknown index="1604"/>
      <Unknown index="1605"/>
      <Unknown index="1615"/>
      <Unknown index="1616"/>
      <Unknown index="1617"/>
      <Unknown index="1634"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
