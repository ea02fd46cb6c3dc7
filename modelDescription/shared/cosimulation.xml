<?xml version="1.0" encoding="UTF-8"?>
<!-- What the generic FMI 2.0 layer (src/fmi2) implements, for every model. build.rs copies the
     CoSimulation attributes (adding modelIdentifier) and the log categories into each
     modelDescription.xml and generates the Rust list of categories the logger accepts. -->
<Shared>
  <CoSimulation
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="2"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error or fmi2Fatal, with the reason"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Steps that return fmi2Discard, with the reason"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
    <Category name="logEvents" description="Initialization, reset, termination and step-size cache changes"/>
  </LogCategories>
</Shared>
