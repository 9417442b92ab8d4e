<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="195" range="242" threshold="187" />
  <horizontal>
    <mul>
      <sub>
        <time />
        <const value="1.271026090603324" />
      </sub>
      <mul>
        <const value="0.19651365716166658" />
        <time />
      </mul>
    </mul>
  </horizontal>
  <vertical>
    <add>
      <sin>
        <time />
      </sin>
      <sin>
        <lrf />
      </sin>
    </add>
  </vertical>
</genome>
