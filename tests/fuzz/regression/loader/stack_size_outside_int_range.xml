<?xml version="1.0"?>
<GAITSYMODE>
<IOCONTROL OldStyleInputs="false"/>
<GLOBAL GravityVector="0 0 0" IntegrationStepSize="1e-4" ERP="0.2" CFM="1e-10" ContactMaxCorrectingVel="100" ContactSurfaceLayer="0.001" AllowInternalCollisions="false" TimeLimit="0" MechanicalEnergyLimit="0" MetabolicEnergyLimit="0" DistanceTravelledBodyID="A" FitnessType="DistanceTravelled"/>
<BODY ID="A" Mass="1" MOI="0.01 0.01 0.01 0 0 0" Position="0.1 -0.2 0.05" Quaternion="0.9 0.1 -0.2 0.3" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<BODY ID="B" Mass="1" MOI="0.01 0.01 0.01 0 0 0" Position="0.4 0.3 0.2" Quaternion="1e308 -0.3 0.1 0.2" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<BODY ID="C" Mass="1" MOI="0.01 0.01 0.01 0 0 0" Position="-0.1 0.05 -0.02" Quaternion="0.7 0.2 0.4 -0.1" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<BODY ID="D" Mass="1" MOI="0.01 0.01 0.01 0 0 0" Position="0.05 0.4 0.3" Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<MUSCLE ID="Line" Type="MinettiAlexander" Strap="TwoPoint" OriginBodyID="A" Origin="-0.2 -0.1 0.1" InsertionBodyID="B" Insertion="0.3 0.25 0.3" PCA="0.0004" FibreLength="0.25" ForcePerUnitArea="300000" VMaxFactor="8" ActivationK="0.17"/>
<MUSCLE ID="Three" Type="MinettiAlexander" Strap="ThreePoint" OriginBodyID="A" Origin="0 0 0" MidPointBodyID="B" MidPoint="0.3 0.4 0" InsertionBodyID="C" Insertion="0.3 0.4 0.12" PCA="0.0004" FibreLength="0.25" ForcePerUnitArea="300000" VMaxFactor="8" ActivationK="0.17"/>
<MUSCLE ID="Pulleys" Type="MinettiAlexander" Strap="NPoint" OriginBodyID="A" Origin="-0.2 -0.1 0.1" ViaPoint0BodyID="C" ViaPoint0="0.05 0.1 0.2" ViaPoint1BodyID="D" ViaPoint1="0.1 0.3 0.05" InsertionBodyID="B" Insertion="0.3 0.25 0.3" PCA="0.0004" FibreLength="0.25" ForcePerUnitArea="300000" VMaxFactor="8" ActivationK="0.17"/>
<MUSCLE ID="Wrap" Type="MinettiAlexander" Strap="CylinderWrap" OriginBodyID="A" Origin="-0.25 -0.05 -0.08" InsertionBodyID="B" Insertion="0.25 -0.03 0.12" CylinderBodyID="C" CylinderPosition="0 0.02 0" CylinderRadius="0.08" CylinderAxis="0.1 -0.15 1" PCA="0.0004" FibreLength="0.25" ForcePerUnitArea="300000" VMaxFactor="8" ActivationK="0.17"/>
<MUSCLE ID="Wrap2" Type="MinettiAlexander" Strap="TwoCylinderWrap" OriginBodyID="A" Origin="-0.3 0.02 -0.08" InsertionBodyID="B" Insertion="0.32 0.01 0.12" CylinderBodyID="C" Cylinder1Position="-0.1 0.02 0" Cylinder1Radius="0.05" Cylinder2Position="0.12 0.01 0.02" Cylinder2Radius="-0.04" CylinderAxis="0.1 -0.15 1" PCA="0.0004" FibreLength="0.25" ForcePerUnitArea="300000" VMaxFactor="8" ActivationK="0.17"/>
<DRIVER ID="Step" Type="Step" Target="Line" DurationValuePairs="0.01 1 0.025 3 0.04 -1" LinearInterpolation="true" DriverRange="0 2"/>
<DRIVER ID="BoxCar" Type="BoxCar" Target="Three" CycleTime="0.05" Delay="0.3" Width="0.2" Height="1"/>
<DRIVER ID="Stacked" Type="StackedBoxCar" Target="Pulleys" StackSize="-1e12" CycleTimes="0.05 0.03" Delays="0.1 0.5" Widths="0.4 0.3" Heights="1 0.8" DriverRange="0 1.5"/>
<DRIVER ID="Cyclic" Type="Cyclic" Target="Wrap" DurationValuePairs="0.01 1 0.02 0.2 0.03 0.6" PhaseDelay="0.25"/>
<DRIVER ID="Fixed" Type="Fixed" Target="Wrap2" Value="0.7"/>
</GAITSYMODE>
